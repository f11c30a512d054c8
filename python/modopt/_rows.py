"""Rows of a search as a generator: the search runs on a thread of its own and hands each row over
through a bounded queue, so neither side holds more than a few hundred rows whatever 2^n is."""
import queue
import threading

_QUEUE_ROWS = 256  # rows in flight between the search and the consumer


class _Stopped(Exception):
    """Raised in on_row when the consumer has gone: the search ends after the row being written."""


def iterate_rows(run, *args, **kwargs):
    """Yields the rows of run(*args, rows=False, on_row=..., **kwargs) as they are written (resumed
    rows first); the summary dict is the generator's return value (StopIteration.value). Closing the
    generator early (break, Ctrl-C) stops the search after the row being written, so a results file
    given as out= keeps every row delivered and resume=True continues it."""
    rows = queue.Queue(maxsize=_QUEUE_ROWS)
    finished = object()
    consumer_gone = threading.Event()
    outcome = {}

    def on_row(row):
        if consumer_gone.is_set():
            raise _Stopped()
        rows.put(row)

    def work():
        try:
            outcome["summary"] = run(*args, rows=False, on_row=on_row, **kwargs)
        except BaseException as e:  # handed to the consumer's thread
            outcome["error"] = e
        finally:
            rows.put(finished)

    worker = threading.Thread(target=work, name="modopt-search", daemon=True)
    worker.start()
    try:
        while True:
            row = rows.get()
            if row is finished:
                break
            yield row
    finally:
        consumer_gone.set()
        while worker.is_alive():  # let a search blocked on a full queue reach on_row and stop
            try:
                rows.get(timeout=0.05)
            except queue.Empty:
                pass
        worker.join()
    error = outcome.get("error")
    if error is not None and not isinstance(error, _Stopped):
        raise error
    return outcome.get("summary")
