#!/usr/bin/env bash
# Installs the Debian packages tmq needs, only those missing (idempotent).
# Usage: deps.sh [fuzz|bench]
set -euo pipefail
pkgs=(g++ make libcgal-dev libgmp-dev libmpfr-dev libeigen3-dev liblpsolve55-dev lp-solve
      libcli11-dev libgtest-dev bats bats-support bats-assert libpng-dev python3
      gnuplot-nox coinor-cbc coinor-libcbc-dev hyperfine time libcgal-demo parallel)
# `deps.sh fuzz`: also what make fuzz needs (clang with libFuzzer)
[[ "${1:-}" == fuzz ]] && pkgs+=(clang)
# `deps.sh bench`: also what make bench needs (GLPK's glpsol, to solve the MPS export side by side)
[[ "${1:-}" == bench ]] && pkgs+=(glpk-utils)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
((${#missing[@]} == 0)) && exit 0
echo "deps: installing ${missing[*]}" >&2
if [[ $(id -u) -ne 0 ]]; then SUDO=sudo; else SUDO=; fi
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
