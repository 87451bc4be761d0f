#!/usr/bin/env bash
# Downloads the Lee Perry-Smith head scan (glTF binary, albedo and normal maps, licence: CC BY 3.0)
# from the three.js repository into assets/lee-perry-smith/, where scenes/lee-perry-smith.json
# finds it. Each file's SHA-256 is checked before it is moved into place; on a failed download
# or a wrong hash the script says so, exits 1 and leaves no file behind.
#   scenes/fetch-lee-perry-smith.sh [--from URL_OR_DIR] [--to DIR]
# --from: another source (a URL prefix such as file:///path/, or a local folder) holding the same
# files, under three.js's names or the local ones; --to: another destination folder.
set -euo pipefail

THREE_JS=https://raw.githubusercontent.com/mrdoob/three.js/r180/examples/models/gltf/LeePerrySmith
# local name, three.js name, SHA-256
FILES=(
  "LeePerrySmith.glb LeePerrySmith.glb 402b8a8ac9f03232e6d64b5962929703a069daf99d3c49ac8eb0e48bedc9c576"
  "Map-COL.jpg Map-COL.jpg e976d73b31407f8d0967412bf468019ed26a5d5a32cf5811aabff7e816458a65"
  "Infinite-Level_02_Tangent_SmoothUV.jpg Infinite-Level_02_Tangent_SmoothUV.jpg 36925e51ad9b324b94e8faf4692da1b4132809f2762bb8d5bd549ffd215d4ca6"
  "LICENSE.txt LeePerrySmith_License.txt 7cf4da43a6ae6d32f7f7d063fe129a19468af6f4fe7c53b937f83959709fcb50"
)

die() { echo "fetch-lee-perry-smith: $*" >&2; exit 1; }

from=$THREE_JS
to="$(cd "$(dirname "$0")/.." && pwd)/assets/lee-perry-smith"
while [ $# -gt 0 ]; do
  case $1 in
    --from) [ $# -ge 2 ] || die "--from needs a URL or a folder"; from=$2; shift 2 ;;
    --to) [ $# -ge 2 ] || die "--to needs a folder"; to=$2; shift 2 ;;
    -h|--help) sed -n '2,8p' "$0"; exit 0 ;;
    *) die "unknown argument '$1' (usage: $0 [--from URL_OR_DIR] [--to DIR])" ;;
  esac
done

# fetch SOURCE_NAME LOCAL_NAME OUT: copies the file from a local folder (under either name) or
# downloads SOURCE_NAME from the URL prefix; prints what failed and returns 1 when it cannot.
fetch() {
  local remote=$1 local_name=$2 out=$3
  if [ -d "$from" ]; then
    local f
    for f in "$from/$remote" "$from/$local_name"; do
      if [ -f "$f" ]; then cp "$f" "$out" && return 0; fi
    done
    echo "fetch-lee-perry-smith: neither $from/$remote nor $from/$local_name exists" >&2
    return 1
  fi
  command -v curl >/dev/null || { echo "fetch-lee-perry-smith: curl is not installed" >&2; return 1; }
  local name
  for name in "$remote" "$local_name"; do
    curl -fsSL --retry 2 -o "$out" "${from%/}/$name" 2>/dev/null && return 0
  done
  echo "fetch-lee-perry-smith: download of ${from%/}/$remote failed" >&2
  rm -f "$out"
  return 1
}

case $from in
  *://*) ;;
  *) [ -d "$from" ] || die "--from $from: no such folder (and not a URL)" ;;
esac
# The files arrive in a temporary folder beside the destination and move in once all are good.
parent=$(dirname "$to")
mkdir -p "$parent" || die "cannot create $parent"
tmp=$(mktemp -d "$parent/.lee-perry-smith.XXXXXX") || die "cannot create a temporary folder in $parent"
trap 'rm -rf "$tmp"' EXIT
for entry in "${FILES[@]}"; do
  read -r local_name remote sha <<<"$entry"
  fetch "$remote" "$local_name" "$tmp/$local_name" || exit 1
  got=$(sha256sum "$tmp/$local_name" | cut -d' ' -f1)
  [ "$got" = "$sha" ] || die "$remote from $from has SHA-256 $got, expected $sha; nothing was kept"
done
# Every file arrived and matched: only now do they replace what was there.
mkdir -p "$to" || die "cannot create $to"
for entry in "${FILES[@]}"; do
  read -r local_name _ _ <<<"$entry"
  chmod 644 "$tmp/$local_name"
  mv -f "$tmp/$local_name" "$to/$local_name"
done
echo "fetch-lee-perry-smith: ${#FILES[@]} files in $to (Infinite, 3D Head Scan by Lee Perry-Smith, CC BY 3.0: see LICENSE.txt)"
