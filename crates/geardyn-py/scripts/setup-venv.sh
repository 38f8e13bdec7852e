#!/usr/bin/env bash
# Creates (or reuses) the virtual environment .venv-py/ at the repository root with the build
# and test dependencies of the Python package (scripts/requirements-test.txt) from PyPI, and
# prints the path of its python. Needs only python3 (>= 3.9, with venv) and network access to
# PyPI; the package itself is installed afterwards with `pip install ./crates/geardyn-py`.
#
#   py=$(crates/geardyn-py/scripts/setup-venv.sh)
#   "$py" -m pip install ./crates/geardyn-py
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../../.." && pwd)"
venv="${GEARDYN_VENV:-$root/.venv-py}"
requirements="$here/requirements-test.txt"
stamp="$venv/.requirements-installed"

python="${PYTHON:-python3}"
if ! "$python" -c 'import sys; sys.exit(sys.version_info < (3, 9))'; then
  echo "setup-venv.sh: $python is older than Python 3.9; set PYTHON=/path/to/python3.9+" >&2
  exit 1
fi
if [ ! -x "$venv/bin/python" ]; then
  echo "creating $venv ..." >&2
  "$python" -m venv "$venv"
fi
# Reinstall only when the requirements changed since the last successful install.
if [ ! -f "$stamp" ] || ! cmp -s "$requirements" "$stamp"; then
  echo "installing $(grep -cv '^\s*\(#\|$\)' "$requirements") requirements into $venv ..." >&2
  "$venv/bin/python" -m pip install --quiet --upgrade pip >&2
  "$venv/bin/python" -m pip install --quiet -r "$requirements" >&2
  cp "$requirements" "$stamp"
fi
echo "$venv/bin/python"
