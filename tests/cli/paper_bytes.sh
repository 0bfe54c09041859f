#!/usr/bin/env bash
# The paper's case (data/scenarios/paper.toml at full N) writes exactly the bytes recorded in
# paper_case.sha256, and products.toml at N = 200 for Sicily in August (its dispatches,
# products and battery check, docs/model.md §20-§22) those of products_case.sha256. A change
# that means to move these results updates the file and says why in its commit message; any
# other change that moves them is a regression.
set -euo pipefail
bin=$1
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$bin" run -q --no-plots --out "$tmp/paper"
(cd "$tmp/paper" && sha256sum --check --strict "$here/paper_case.sha256")
"$bin" run "$here/../../data/scenarios/products.toml" --heaters 200 --areas Sicily --months 8 \
    -q --no-plots --out "$tmp/products"
(cd "$tmp/products" && sha256sum --check --strict "$here/products_case.sha256")
