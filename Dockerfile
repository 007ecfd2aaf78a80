# mmode with Debian's Singular, run as the unprivileged user mmode (uid 10001).
# The first RUN line is the README's run command as it stands: its set-up (the one CI
# runs, minus the test extra) and the paper's slider-crank, so a fresh-machine defect
# in either fails the build; then the clean-up, in the same layer so nothing of it
# stays. tests/test_readme.py keeps the two equal; tests/test_docker.py builds and runs.
#   docker build -t mmode .
#   docker run --rm mmode analyze /src/mechanisms/four-bar-equal-links.yaml
#   docker run --rm -v "$PWD/mechanisms:/data:ro" mmode analyze /data/four-bar-equal-links.yaml
# .dockerignore lets in only what `pip install .` needs, plus mechanisms/.
FROM debian:bookworm-slim
ARG DEBIAN_FRONTEND=noninteractive
COPY . /src
WORKDIR /src
RUN apt-get update && apt-get install -y --no-install-recommends singular python3 python3-venv && python3 -m venv /opt/mmode && /opt/mmode/bin/pip install . && ln -sf /opt/mmode/bin/mmode /usr/local/bin/mmode && mmode analyze mechanisms/slider-crank-two-circles.yaml --plots slider-crank-pictures \
 && apt-get clean && rm -rf /var/lib/apt/lists/* /root/.cache /src/build /src/*.egg-info /src/slider-crank-pictures /tmp/*
# The extra: Dask for docker-compose.yml's scheduler and workers (--scheduler).
RUN /opt/mmode/bin/pip install --no-cache-dir '/src[dask]' && rm -rf /src/build /src/*.egg-info /tmp/*
RUN useradd --create-home --uid 10001 mmode
USER mmode
WORKDIR /home/mmode
ENTRYPOINT ["mmode"]
CMD ["--help"]
