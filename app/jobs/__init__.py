"""The job machinery: the jobs table as a queue (claims, leases, progress), running one job,
the runners that start workers (embedded processes, Celery), the geometry cache of a worker,
and the matrix's chunks shared out through Redis. Knows no HTTP."""
