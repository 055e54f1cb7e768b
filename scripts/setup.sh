#!/usr/bin/env bash
# Create the project's virtual environment in .venv and install skilltransfer with its pinned
# dependencies (and the dev tools: pytest, hypothesis, ruff). Safe to run again.
set -euo pipefail
cd "$(dirname "$0")/.."
PY=${PYTHON:-python3.11}
command -v "$PY" >/dev/null 2>&1 || PY=python3
"$PY" -c 'import sys; assert sys.version_info[:2] == (3, 11), "skilltransfer needs Python 3.11, found " + sys.version' 
[ -x .venv/bin/python ] || "$PY" -m venv .venv
.venv/bin/python -m pip install -q --upgrade pip
.venv/bin/python -m pip install -q -e ".[dev]"
echo "skilltransfer installed in $(pwd)/.venv"
