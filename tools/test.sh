#!/usr/bin/env bash
# Run the whole isoplat test suite: lint, library tests, and nbval execution of every notebook.
#
#   bash tools/test.sh            (extra arguments are passed to pytest)
#
# Creates .venv if missing and installs the pinned test dependencies (constraints.txt).
set -euo pipefail

cd "$(dirname "${BASH_SOURCE[0]}")/.."
ROOT="$(pwd)"
VENV="${ROOT}/.venv"
PY="${VENV}/bin/python"

export MPLBACKEND=Agg
export PYTHONHASHSEED=0
export PYDEVD_DISABLE_FILE_VALIDATION=1

# shellcheck source=tools/_venv.sh
source "${ROOT}/tools/_venv.sh"
ensure_venv "book,test,browser,live"

echo "==> ruff"
"${VENV}/bin/ruff" check src tests benchmarks tools

echo "==> pytest (library tests + nbval of every book notebook)"
"${PY}" -m pytest tests book --nbval-lax -p no:cacheprovider "$@"
