# A Dask cluster for `mmode batch` and `mmode check`: a scheduler and two workers, all
# from the project's image (see "Batch runs on a Dask cluster" in the README).
#
#   mkdir -p out && chmod a+w out          # the containers run as uid 10001
#   docker compose up -d --build scheduler worker
#   docker compose run --rm mmode check . --scheduler tcp://scheduler:8786 --junit /out/mmode.xml
#   docker compose down                    # down -v also drops the shared cache
#
# Every container sees the specs at /data (read-only; MMODE_SPECS, default ./mechanisms)
# and works there, so a path means the same to mmode and to the workers; /out is for
# --out and --junit.  The workers share the home folder of user mmode (a volume), so
# they share mmode's default cache, ~/.cache/mmode.  The image must have Dask in
# /opt/mmode (the dask extra: pip install '.[dask]'), which gives /opt/mmode/bin/dask.

x-mmode: &mmode
  image: mmode
  build: .
  init: true  # signals reach the Python process; orphans are reaped
  working_dir: /data
  volumes:
    - ${MMODE_SPECS:-./mechanisms}:/data:ro
    - ${MMODE_OUT:-./out}:/out
    - mmode-home:/home/mmode

services:
  scheduler:
    <<: *mmode
    entrypoint: ["/opt/mmode/bin/dask", "scheduler", "--port", "8786", "--no-dashboard"]
    ports:
      - "127.0.0.1:8786:8786"  # for an mmode on this host that sees the specs at /data

  worker:
    <<: *mmode
    # One thread: one spec at a time per worker; scale with --scale worker=N.  No
    # memory limit of Dask's: mmode limits each Singular process itself.
    entrypoint: ["/opt/mmode/bin/dask", "worker", "tcp://scheduler:8786", "--nthreads", "1",
                 "--memory-limit", "0", "--no-dashboard"]
    environment:
      MMODE_CORES: "${MMODE_WORKER_CORES:-1}"  # the cores each worker's analysis may use
    depends_on: [scheduler]
    deploy:
      replicas: 2

  mmode:  # the client: docker compose run --rm mmode check . --scheduler tcp://scheduler:8786
    <<: *mmode
    profiles: ["client"]
    depends_on: [scheduler, worker]

volumes:
  mmode-home:
