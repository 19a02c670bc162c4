"""The render pool: worker processes behind one bounded queue, in the API process.

- :mod:`service.pool.pool`      :class:`RenderPool`: queue, deadlines, crash recovery, status
- :mod:`service.pool.dispatch`  which idle worker takes which job (a pure function)
- :mod:`service.pool.process`   one spawned worker as the pool sees it: process, pipe, reader
- :mod:`service.pool.protocol`  the messages over the pipe
- :mod:`service.pool.worker`    what runs inside a worker process (the ``spawn`` target)
- :mod:`service.pool.warmup`    a fresh worker's first renders
- :mod:`service.pool.quarantine` jobs that crashed two workers, refused for a while
- :mod:`service.pool.svg_size`  an SVG's size bound, checked before it is written

Nothing is imported here: a worker process imports only what it runs.
"""
