#!/usr/bin/env bash
# Builds the docs site (mkdocs + mkdocs-material, from Debian) into BUILD/docs/site, from docs/
# and the pages generated from the built tool (scripts/docs_pages.py). --strict: a broken link,
# a page missing from the navigation's targets or a command without its page fails it.
#   scripts/docs.sh [BUILD]        BUILD: a build folder with throwcam and the Python module
#                                  (default build/release); open BUILD/docs/site/index.html
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build/release}"
throwcam="$build/app/throwcam"
[ -x "$throwcam" ] || { echo "docs.sh: no $throwcam: build it first (scripts/build.sh)" >&2; exit 2; }
command -v mkdocs >/dev/null || { echo "docs.sh: no mkdocs: run scripts/setup.sh" >&2; exit 2; }
out="$build/docs"
mkdir -p "$out"
python3 scripts/docs_pages.py --throwcam "$throwcam" --python "$build/python" --out "$out/src"
cat >"$out/mkdocs.yml" <<EOF
INHERIT: $PWD/mkdocs.yml
docs_dir: src
site_dir: site
EOF
# Every page under docs/ is in the navigation (mkdocs only notes the others).
for page in $(cd "$out/src" && find docs -name '*.md' | sort); do
  grep -q "^ *- .*: ${page}\$\|^ *- ${page}\$" mkdocs.yml ||
    { echo "docs.sh: $page is not in mkdocs.yml's nav" >&2; exit 1; }
done
rm -rf "$out/site"
mkdocs build --strict --quiet -f "$out/mkdocs.yml"
echo "docs.sh: the site is in $out/site ($(find "$out/site" -name '*.html' | wc -l) pages)"
