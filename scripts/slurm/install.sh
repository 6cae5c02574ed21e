#!/usr/bin/env bash
# Installs Debian's Slurm (slurm-wlm: slurmctld, slurmd, the client commands)
# and munge when missing (idempotent; sudo when not root). The packages'
# system services are not used: scripts/slurm/local_cluster.sh starts private
# daemons of its own. Exit 0 installed, 77 when they cannot be installed here
# (no root and no password-less sudo, or apt-get failed: one line says which).
set -euo pipefail
PACKAGES=(slurm-wlm munge)
missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
command -v apt-get >/dev/null || { echo "slurm install: SKIP: no apt-get to install ${missing[*]} (not Debian?)" >&2; exit 77; }
SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null && sudo -n true 2>/dev/null \
    || { echo "slurm install: SKIP: ${missing[*]} missing and neither root nor password-less sudo to install them" >&2; exit 77; }
  SUDO="sudo -n"
fi
echo "slurm install: installing ${missing[*]}"
if ! { $SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"; } >&2; then
  echo "slurm install: SKIP: apt-get could not install ${missing[*]}" >&2
  exit 77
fi
