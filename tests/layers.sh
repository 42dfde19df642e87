#!/usr/bin/env bash
# The layers of docs/architecture.md, enforced: every `#include "…"` and `#include
# <washout/…>` of a file under a
# folder of its table names a header of that folder or of one the folder may include.
# A header is found by its name among the folders (include/washout's as "washout/NAME").
# Usage: layers.sh SOURCE_DIR
set -euo pipefail
src=$1
doc=$src/docs/architecture.md
table=$(awk -F'|' '/^\| folder \| layer \| may include \|/ { on = 1; next }
                   on && /^\| ---/ { next }
                   on && /^\|/ { gsub(/^ +| +$/, "", $2); gsub(/^ +| +$/, "", $4); print $2 "|" $4; next }
                   on { exit }' "$doc")
[ -n "$table" ] || { echo "$doc: no table 'folder | layer | may include'"; exit 1; }
declare -A allowed
folders=()
while IFS='|' read -r folder may; do
  [ -d "$src/$folder" ] || { echo "$doc: no folder $folder"; exit 1; }
  allowed[$folder]="$folder $may"
  folders+=("$folder")
done <<<"$table"

# Every folder of src/ is in the table (a new one is placed in a layer, not left out).
for d in "$src"/src/*/; do
  d=${d%/}; d=src/${d##*/}
  [ -n "${allowed[$d]+x}" ] || { echo "$doc: $d is in no layer"; exit 1; }
done

# owner NAME: the folder that holds the header an include names.
owner() {
  local name=$1 f
  for f in "${folders[@]}"; do
    if [ "$f" = include/washout ]; then
      [[ $name == washout/* && -f $src/include/$name ]] && { echo "$f"; return; }
    elif [ -f "$src/$f/$name" ]; then
      echo "$f"; return
    fi
  done
  [[ $name == washout/version.hpp ]] && { echo include/washout; return; }  # configured
  echo "?"
}

fail=0
checked=0
for folder in "${folders[@]}"; do
  while IFS= read -r -d '' file; do
    while IFS= read -r name; do
      o=$(owner "$name")
      checked=$((checked + 1))
      if [ "$o" = "?" ]; then
        echo "${file#"$src"/}: includes \"$name\", which no folder of the table holds"; fail=1
      elif [[ " ${allowed[$folder]} " != *" $o "* ]]; then
        echo "${file#"$src"/}: includes \"$name\" of $o, above its layer (docs/architecture.md)"; fail=1
      fi
    done < <(sed -n -e 's/^[[:space:]]*#[[:space:]]*include[[:space:]]*"\([^"]*\)".*/\1/p' \
                    -e 's/^[[:space:]]*#[[:space:]]*include[[:space:]]*<\(washout\/[^>]*\)>.*/\1/p' "$file")
  done < <(find "$src/$folder" -maxdepth 1 -type f \( -name '*.hpp' -o -name '*.cpp' -o -name '*.h' \) -print0)
done
[ "$fail" = 0 ] && echo "$checked includes in ${#folders[@]} folders follow the layers"
exit "$fail"
