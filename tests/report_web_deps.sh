#!/usr/bin/env bash
# CTest fixture of the report's browser tests: installs web/package-lock.json's packages
# (playwright-core, pngjs, esbuild, three) into the build tree with `npm ci`, once per lock file.
# Usage: report_web_deps.sh <source>/web <build>/web
set -euo pipefail
src=$1
dst=$2
if ! command -v npm >/dev/null 2>&1; then
  echo "report_web_deps: npm not found (scripts/setup installs Node.js and npm)" >&2
  exit 1
fi
major=$(node -p 'process.versions.node.split(".")[0]' 2>/dev/null || echo 0)
if [ "$major" -lt 20 ]; then
  echo "report_web_deps: Node.js $(node --version 2>/dev/null) is too old: playwright-core needs Node.js >= 20" >&2
  exit 1
fi
mkdir -p "$dst"
want=$(cat "$src/package.json" "$src/package-lock.json" | sha256sum | cut -d' ' -f1)
if [ -d "$dst/node_modules" ] && [ "$(cat "$dst/.lock-stamp" 2>/dev/null)" = "$want" ]; then
  echo "report_web_deps: $dst/node_modules is up to date"
  exit 0
fi
cp "$src/package.json" "$src/package-lock.json" "$dst/"
(cd "$dst" && npm ci --no-audit --no-fund --loglevel=error)
echo "$want" > "$dst/.lock-stamp"
echo "report_web_deps: installed into $dst/node_modules"
