# The convoy's container image: sim_server, convoy_agent, convoy_gs and convoy_bench with the
# QoS profiles and missions. Stage 1 builds with the project's own scripts on Debian 12 and
# installs (cmake --install); stage 2 keeps only the runtime libraries and the installed tree.
#   docker build -f docker/Dockerfile -t convoy-dds .      (from the repository root)

FROM debian:bookworm-slim AS build
WORKDIR /src
COPY . /src
RUN rm -rf build build-* out \
 && scripts/install-deps \
 && scripts/build --target installed_programs \
 && cmake --install build --prefix /usr/local/convoy-install

FROM debian:bookworm-slim
RUN apt-get update -qq \
 && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
      libfastrtps2.9 libfastcdr1 libprotobuf32 libfmt9 libedit2 libcpp-httplib0.11 \
      fastdds-tools python3 python3-matplotlib \
 && rm -rf /var/lib/apt/lists/*
# Only the installed tree: executables in /usr/local/bin, missions, QoS profiles and scripts in
# /usr/local/share/convoy-dds, found relative to the executables.
COPY --from=build /usr/local/convoy-install/ /usr/local/
CMD ["convoy_gs", "--help"]
