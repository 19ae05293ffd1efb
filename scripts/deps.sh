#!/usr/bin/env bash
# Installs the Debian packages unthrottled needs, if any is missing (apt-get, as root).
# slurm-wlm and munge: the one-node Slurm cluster test (tests/slurm_cluster_test.py); srun's
# pmix plugin loads libpmix.so, from libpmix-dev, which libopenmpi-dev depends on.
# clang and libclang-rt-dev (its sanitizer and libFuzzer runtimes): the sanitizer build.
# python3-setuptools, python3-wheel, python3-venv: `pip install .` of the Python package
# (pyproject.toml, docs/python.md) and its test in a temporary venv.
set -euo pipefail
packages=(build-essential cmake pkg-config coinor-libipopt-dev libeigen3-dev libnlopt-cxx-dev
          libyaml-cpp-dev libcli11-dev nlohmann-json3-dev libgtest-dev libbenchmark-dev
          libopenblas0-serial libsuitesparse-dev python3-matplotlib libopenmpi-dev openmpi-bin
          slurm-wlm munge pybind11-dev python3-pybind11 python3-dev python3-numpy python3-pytest
          python3-setuptools python3-wheel python3-venv clang libclang-rt-dev)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
if [ "$(id -u)" -ne 0 ]; then
  echo "deps.sh: missing packages: ${missing[*]}; run as root or: sudo apt-get install ${missing[*]}" >&2
  exit 1
fi
echo "deps.sh: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
apt-get update -q >&2
apt-get install -y -q --no-install-recommends "${missing[@]}" >&2
