#!/bin/sh
# Install rqs into a virtual environment of its own and run a command there.
#
#   sh scripts/install.sh rqs scripts/demo.rqs          # install if needed, run the demo
#   sh scripts/install.sh --extras test python -m pytest -q
#   sh scripts/install.sh                               # (re)install only; then .venv/bin/rqs
#
# A virtual environment works with any Python 3.11+, the system Python of a
# Debian or Ubuntu machine included (PEP 668 refuses `pip install` into that one,
# not into a venv).  The command runs with the venv's bin/ first on PATH.
#
#   PYTHON             the Python to make the venv with (default python3)
#   RQS_VENV           where the venv lives (default .venv in the checkout)
#   RQS_VENV_OPTIONS   extra options of `python -m venv` (e.g. --system-site-packages)
#   RQS_PIP_OPTIONS    extra options of `pip install` (e.g. --no-build-isolation)
set -eu

here=$(cd "$(dirname "$0")/.." && pwd)
python=${PYTHON:-python3}
venv=${RQS_VENV:-$here/.venv}
extras=
if [ "${1:-}" = "--extras" ]; then
    [ $# -ge 2 ] || { echo "install.sh: --extras needs a list, e.g. --extras test" >&2; exit 2; }
    extras=$2
    shift 2
fi

if [ ! -x "$venv/bin/python" ]; then
    if ! "$python" -c 'import ensurepip, venv' 2>/dev/null; then
        echo "install.sh: $python cannot make virtual environments; on Debian or Ubuntu:" >&2
        echo "    sudo apt-get install python3-venv" >&2
        exit 1
    fi
    # shellcheck disable=SC2086  # the options are words
    "$python" -m venv ${RQS_VENV_OPTIONS:-} "$venv"
fi

# Reinstall when the extras or pyproject.toml changed since the last install.
stamp="$venv/.rqs-installed"
if [ ! -f "$stamp" ] || [ "$(cat "$stamp")" != "$extras" ] || [ "$here/pyproject.toml" -nt "$stamp" ]; then
    # shellcheck disable=SC2086
    "$venv/bin/python" -m pip install -q ${RQS_PIP_OPTIONS:-} -e "$here${extras:+[$extras]}"
    printf '%s' "$extras" > "$stamp"
fi

[ $# -gt 0 ] || exit 0
PATH="$venv/bin:$PATH"
export PATH
exec "$@"
