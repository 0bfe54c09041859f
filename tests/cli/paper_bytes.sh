#!/usr/bin/env bash
# The paper's case (data/scenarios/paper.toml at full N) writes exactly the bytes recorded in
# paper_case.sha256. A change that means to move these results updates that file and says
# why in its commit message; any other change that moves them is a regression.
set -euo pipefail
bin=$1
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$bin" run -q --no-plots --out "$tmp/paper"
(cd "$tmp/paper" && sha256sum --check --strict "$here/paper_case.sha256")
