"""Performance benchmarks of the paper solver against IPOPT and L-BFGS-B (not tests).

Run ``make bench`` (``.venv/bin/python -m benchmarks.run``); see benchmarks/README.md.

Importing the package pins the BLAS/OpenMP thread pools (numpy's OpenBLAS, CasADi's libgomp)
to one thread unless the environment already sets them: the problems are small, threads only
add overhead, and on a shared 2-core machine an oversubscribed pool turned 1 ms L-BFGS-B solves
into 100 ms ones. Import it before numpy.
"""
import os

THREAD_VARIABLES = ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS")
for _name in THREAD_VARIABLES:
    os.environ.setdefault(_name, "1")
