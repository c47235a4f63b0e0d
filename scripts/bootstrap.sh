#!/usr/bin/env bash
# Installs the Debian packages ontoplan needs, only those that are missing.
# Idempotent: a second run installs nothing and takes about a second.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git ccache clang-format
  libeigen3-dev liboctomap-dev libompl-dev libboost-dev libboost-filesystem-dev
  libsqlite3-dev sqlite3 libcgal-dev libgmp-dev libmpfr-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libserd-dev serdi libraptor2-dev libcli11-dev libedit-dev libtomlplusplus-dev libpcre2-dev
  libcpp-httplib-dev libssl-dev curl python3-rdflib libspdlog-dev
  tmux librsvg2-bin doxygen
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "bootstrap: installing ${missing[*]}" >&2
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
