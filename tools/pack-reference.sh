#!/usr/bin/env bash
# Packs reference_data/ (the golden tables and their manifests), scenes/ and
# the docs needed to read them as a versioned archive that
# CI elsewhere can fetch and pin by its SHA-256:
#   OUT/capmob-reference-data-VERSION.tar.gz    (reproducible: sorted names,
#                                                fixed owner and mtime, gzip -n)
#   OUT/capmob-reference-data-VERSION.README    its SHA-256 and how to check it
# Two packs of one checkout give the same bytes (tests/pack-reference.sh).
# Usage: tools/pack-reference.sh [OUT]   (default: dist/)
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-$top/dist}
ver=$(sed -n 's/^project(capmob VERSION \([0-9.]*\).*/\1/p' "$top/CMakeLists.txt")
name=capmob-reference-data-$ver
mkdir -p "$out"
# the commit's time when in git (stable for a tagged release), else 0
epoch=$(git -C "$top" log -1 --format=%ct 2>/dev/null || echo 0)
files=(reference_data scenes LICENSE CITATION.cff)
for d in docs/definitions.md docs/table-format.md docs/verify.md docs/scenes.md; do
    [ -e "$top/$d" ] && files+=("$d")
done
tar -C "$top" --sort=name --mtime="@$epoch" --owner=0 --group=0 --numeric-owner \
    --transform "s,^,$name/," -cf - "${files[@]}" | gzip -n -9 >"$out/$name.tar.gz"
sha=$(sha256sum "$out/$name.tar.gz" | cut -c1-64)
cat >"$out/$name.README" <<EOT
capmob golden tables, version $ver

  $name.tar.gz
  SHA-256 $sha

The certified reference tables of capmob $ver (reference_data/, one directory
per shipped scene with its manifest), the scenes that made them, and the docs
to read them.  Check a download before use:

  echo "$sha  $name.tar.gz" | sha256sum -c

then compare an implementation with capmob verify REFERENCE CANDIDATE
(docs/verify.md).  The tables are dedicated to the public domain (CC0 1.0,
reference_data/LICENSE-CC0).
EOT
echo "$out/$name.tar.gz $sha"
