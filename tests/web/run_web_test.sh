#!/usr/bin/env bash
# run_web_test.sh BAKE PLAY PACKAGE_DIR WORK_DIR: the ctest driver of tests/web/web_test.mjs. Makes its files
# (tests/support/make_binding_files.sh), checks the package folder with npm, then runs the browser test.
set -euo pipefail
bake="$1" play="$2" package="$3" work="$4"
here="$(cd "$(dirname "$0")" && pwd)"
root="$here/../.."
"$(dirname "$0")/../support/make_binding_files.sh" "$bake" "$play" "$work"
# The package folder is one npm accepts, with the module and its types in it.
packed="$(cd "$work" && npm pack --dry-run --json "$package" 2>/dev/null)"
for f in index.mjs index.d.ts seamless_wasm.mjs seamless_wasm.wasm package.json; do
  grep -q "\"path\": \"$f\"" <<<"$packed" || { echo "web test: FAILED: npm pack leaves out $f" >&2; exit 1; }
done
exec node "$here/web_test.mjs" "$package" "$root/web/demo" "$work"
