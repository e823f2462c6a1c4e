#!/usr/bin/env bash
# `make lock`: resolve every direct and transitive dependency afresh, under constraints.txt, in a throw-away
# virtualenv, and write the exact versions to requirements.lock. Run it on purpose only (see the README):
# then `make test`, and if a mesh-making package moved, regenerate what depends on it.
set -euo pipefail
cd "$(dirname "$0")/.."
venv=.lock-venv
rm -rf "$venv"
trap 'rm -rf "$venv"' EXIT
python3 -m venv "$venv"
"$venv/bin/python" -m pip install -q --upgrade pip setuptools
"$venv/bin/python" -m pip install -q -c constraints.txt torch==2.13.0
"$venv/bin/python" -m pip install -q -c constraints.txt -e ".[dev]"
{
  echo "# Exact versions of every dependency of machagrasp[dev], written by \`make lock\` ($(date -u +%Y-%m-%d))."
  echo "# Platform: Python $("$venv/bin/python" -c 'import platform; print(platform.python_version())'), $(uname -s) $(uname -m). Do not edit by hand."
  echo "# \`make install\` and .ci/run install exactly this, then the project itself with --no-deps."
  "$venv/bin/python" -m pip freeze --all --exclude-editable | grep -v '^machagrasp'
} > requirements.lock.tmp
mv requirements.lock.tmp requirements.lock
echo "wrote requirements.lock ($(grep -vc '^#' requirements.lock) packages)"
