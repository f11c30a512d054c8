#!/usr/bin/env bash
# libmpi must come before Ipopt's libraries among the binary's dependencies: MUMPS' sequential
# build (libdmumps_seq, which libipopt needs) exports do-nothing MPI_Init, MPI_Comm_rank and
# MPI_Finalize, and the dynamic loader takes a symbol from the first library that has it.
# usage: link_order.sh MODOPT
set -euo pipefail
needed=$(readelf -d "$1" | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p')
first() { echo "$needed" | grep -n "$1" | head -1 | cut -d: -f1 || true; }
mpi=$(first '^libmpi\.') ipopt=$(first '^libipopt\.') mumps=$(first 'mumps')
[ -n "$mpi" ] || { echo "FAIL: $1 does not link libmpi"; exit 1; }
for other in "$ipopt" "$mumps"; do
  if [ -n "$other" ] && [ "$other" -lt "$mpi" ]; then echo "FAIL: libmpi comes after Ipopt/MUMPS:"; echo "$needed"; exit 1; fi
done
echo "ok: libmpi is dependency $mpi, before libipopt (${ipopt:-absent}) and MUMPS (${mumps:-not direct})"
