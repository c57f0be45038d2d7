# The convoy's container image: sim_server, convoy_agent and convoy_gs with the QoS profiles
# and missions. Stage 1 builds with the project's own scripts on Debian 12; stage 2 keeps only
# the runtime libraries and what the processes need.
#   docker build -f docker/Dockerfile -t convoy-dds .      (from the repository root)

FROM debian:bookworm-slim AS build
WORKDIR /src
COPY . /src
RUN rm -rf build build-* out \
 && scripts/install-deps \
 && scripts/build --target sim_server --target convoy_agent_main --target convoy_gs

FROM debian:bookworm-slim
RUN apt-get update -qq \
 && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
      libfastrtps2.9 libfastcdr1 libprotobuf32 libfmt9 libedit2 \
      fastdds-tools python3 python3-matplotlib \
 && rm -rf /var/lib/apt/lists/*
# Same paths as in the build stage: the binaries find qos/ at ../../qos and the report finds
# scripts/plot_convoy.py where it was built.
WORKDIR /src
COPY --from=build /src/build/bin/sim_server /src/build/bin/convoy_agent /src/build/bin/convoy_gs \
     /src/build/bin/
COPY qos /src/qos
COPY missions /src/missions
COPY scripts/plot_convoy.py /src/scripts/plot_convoy.py
COPY docker/ground_station.sh /src/docker/ground_station.sh
ENV PATH=/src/build/bin:$PATH
CMD ["convoy_gs", "--help"]
