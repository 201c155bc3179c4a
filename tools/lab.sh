#!/usr/bin/env bash
# Open the book's chapters as live notebooks in JupyterLab on http://127.0.0.1:8888
#
#   bash tools/lab.sh                 (extra arguments go to jupyter lab, e.g. --port=8890)
#
# Installs the pinned "live" extra (JupyterLab) into .venv beside the book's packages, so the
# notebooks' "python3" kernel is .venv's Python with isoplat and ipywidgets. JupyterLab serves
# all of its assets itself; the flags below switch off the only features that would reach the
# web (news feed, update check, extension catalogue).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
ROOT="$(pwd)"
VENV="${ROOT}/.venv"
# shellcheck source=tools/_venv.sh
source "${ROOT}/tools/_venv.sh"
ensure_venv "book,live" >&2
root_flag=()
[[ "$(id -u)" == 0 ]] && root_flag=(--allow-root)   # CI machines and containers run as root
exec "${VENV}/bin/jupyter" lab --no-browser --ServerApp.ip=127.0.0.1 \
    --ServerApp.root_dir="${ROOT}" \
    --LabApp.news_url=None \
    --LabApp.check_for_updates_class=jupyterlab.NeverCheckForUpdate \
    --LabApp.extension_manager=readonly \
    --LabApp.app_settings_dir="${ROOT}/share/jupyter/lab/settings" \
    "${root_flag[@]}" "$@"
