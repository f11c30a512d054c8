# filled in by a later layer
