#!/usr/bin/env bash
# The committed web/dist (what the C++ build embeds into report pages) must be what
# `npm run build` makes of web/src with the locked packages. Builds a copy in the build tree.
# Usage: report_bundle_current.sh <source>/web <build>/web   (after report_web_deps.sh)
set -euo pipefail
src=$1
dst=$2
rm -rf "$dst/src" "$dst/dist"
cp -r "$src/src" "$dst/src"
(cd "$dst" && npm run --silent build >/dev/null 2>&1) || { echo "npm run build failed in $dst" >&2; exit 1; }
status=0
for f in report.bundle.js report.bundle.css; do
  if cmp -s "$src/dist/$f" "$dst/dist/$f"; then
    echo "web/dist/$f is current ($(wc -c < "$dst/dist/$f") bytes)"
  else
    echo "web/dist/$f is stale: run 'cd web && npm ci && npm run build' and commit web/dist" >&2
    status=1
  fi
done
exit $status
