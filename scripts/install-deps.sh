#!/usr/bin/env bash
# Installs, with apt, exactly the Debian 12 packages itplan needs that are not
# installed yet. Idempotent; prints nothing when nothing is missing.
# Usage: scripts/install-deps.sh [--bench]   (--bench is kept for old scripts:
# OMPL, which bench/ compares with and tests/geometry/CurvesOmplTest.cpp
# checks our curves against, is always installed now; never linked into the library)
set -euo pipefail

packages=(
  build-essential cmake ninja-build ccache pkg-config git curl
  libeigen3-dev libboost-graph-dev libfcl-dev libnlopt-cxx-dev
  libcgal-dev libgmp-dev libmpfr-dev
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libspdlog-dev
  libgtest-dev libgmock-dev librapidcheck-dev libbenchmark-dev libnanoflann-dev
  libcairo2-dev librsvg2-bin libgdal-dev libgeos-dev
  clang clang-format libfuzzer-14-dev libclang-rt-14-dev
  python3 python3-networkx python3-matplotlib python3-pil
  chromium chromium-driver python3-selenium fonts-dejavu-core
  python3-dev pybind11-dev python3-numpy python3-pytest python3-distributed
  python3-geopandas python3-pandas python3-yaml gdal-bin libompl-dev ompl-demos locales libcpp-httplib-dev
)

# Node.js and npm for the MCAP export's tests (scripts/npm-readers.sh): Debian's,
# unless a Node.js that has npm is there already (its packages would clash).
if ! command -v npm >/dev/null; then packages+=(nodejs npm); fi

# A locale whose decimal mark is a comma, for the test that numbers in text
# do not follow the process's locale (tests/core/NumbersTest.cpp).
ensure_comma_locale() {
  locale -a 2>/dev/null | grep -qi '^de_DE\.utf-\?8$' && return 0
  local sudo=""
  if [[ $(id -u) -ne 0 ]]; then sudo="sudo"; fi
  $sudo sed -i 's/^# *de_DE.UTF-8 UTF-8/de_DE.UTF-8 UTF-8/' /etc/locale.gen
  grep -q '^de_DE.UTF-8 UTF-8' /etc/locale.gen || echo 'de_DE.UTF-8 UTF-8' | $sudo tee -a /etc/locale.gen >/dev/null
  $sudo locale-gen >/dev/null 2>&1 || echo "install-deps: locale-gen failed; NumbersTest skips its locale case" >&2
}

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done
if ((${#missing[@]} > 0)); then
  echo "install-deps: installing ${missing[*]}" >&2
  sudo=""
  if [[ $(id -u) -ne 0 ]]; then sudo="sudo"; fi
  export DEBIAN_FRONTEND=noninteractive
  # A fresh machine has no package lists yet; refresh them only when needed.
  if ! $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null 2>&1; then
    $sudo apt-get update -qq >/dev/null
    $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
  fi
fi
ensure_comma_locale
