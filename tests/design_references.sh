#!/bin/sh
# tests.design_references: every design reference in the tree can be followed.
#   - a section sign followed by a number (e.g. "docs/design.md §5.2") names a
#     numbered heading of docs/design.md;
#   - "eq. N" / "eqs. N-M" names equations listed in docs/design.md §4.2;
#   - a link to docs/design.md#anchor names one of its headings;
#   - "design notes" appears only beside a docs/design.md citation.
# Usage: design_references.sh SOURCE_DIR [FILE...]
# With FILEs, only those are scanned (the test of the test uses this).
set -eu
export LC_ALL=C.UTF-8
root=$1
shift
design="$root/docs/design.md"
[ -f "$design" ] || { echo "no $design"; exit 1; }

# The numbered headings: "## §5 ..." and "### §5.2 ...".
sections=$(sed -n 's/^#\{2,4\} §\([0-9][0-9.]*[0-9]\|[0-9]\) .*/\1/p' "$design")
# The paper's equations: the rows "| eq. N |" and "| eqs. N–M |" of §4.2.
equations=$(sed -n 's/^| eqs\{0,1\}\. \([0-9][0-9]*\)\(–\([0-9][0-9]*\)\)\{0,1\} |.*/\1 \3/p' "$design" |
  awk '{ last = ($2 == "") ? $1 : $2; for (n = $1; n <= last; n++) print n }')
# The anchors a Markdown viewer gives its headings (lower case, punctuation
# dropped, spaces as hyphens), for links such as docs/design.md#3-error-model.
anchors=$(sed -n 's/^#\{1,6\} //p' "$design" | tr 'A-Z' 'a-z' | sed 's/[^[:alnum:] _-]//g; s/ /-/g')
[ -n "$sections" ] || { echo "docs/design.md has no numbered heading"; exit 1; }
[ -n "$equations" ] || { echo "docs/design.md lists no equation of the paper"; exit 1; }

if [ $# -eq 0 ]; then
  cd "$root"
  set -- $(find lib include props verify cli bench peers examples cmake tests fuzz scripts docs \
             -type f \( -name '*.hpp' -o -name '*.cpp' -o -name '*.h' -o -name '*.cmake' -o -name '*.txt' \
                        -o -name '*.sh' -o -name '*.md' -o -name '*.in' -o -name '*.list' \) \
             ! -path tests/design_references.sh ! -path tests/design_references_bad.txt 2>/dev/null | sort) \
         README.md CONTRIBUTING.md CHANGELOG.md CMakeLists.txt $(ls scripts/* 2>/dev/null)
fi
# Only the files that cite something at all are read line by line.
set -- $(grep -l -i -e '§' -e 'design\.md#' -e '\beqs\{0,1\}\.' -e 'design notes' "$@" 2>/dev/null || true)

for file in "$@"; do
  [ -f "$file" ] || continue
  # Section references.
  grep -no '§[0-9][0-9.]*[0-9]\|§[0-9]' "$file" | while IFS=: read -r line ref; do
    number=${ref#§}
    if ! printf '%s\n' "$sections" | grep -qx "$number"; then
      echo "$file:$line: $ref is no section of docs/design.md"
    fi
  done
  # A range such as "§1.2-1.3": its end is a section too.
  grep -no '§[0-9][0-9.]*-[0-9][0-9.]*[0-9]' "$file" | while IFS=: read -r line ref; do
    number=${ref#*-}
    if ! printf '%s\n' "$sections" | grep -qx "$number"; then
      echo "$file:$line: $ref ends at no section of docs/design.md"
    fi
  done
  # Equation references: "eq. 6", "Eqs. 3-7", "eqs. 35–49".
  grep -noi '\beqs\{0,1\}\. \{0,1\}[0-9][0-9]*\([-–][0-9][0-9]*\)\{0,1\}' "$file" | while IFS=: read -r line ref; do
    numbers=$(printf '%s\n' "$ref" | sed 's/^[^0-9]*//; s/[-–]/ /')
    for n in $numbers; do
      if ! printf '%s\n' "$equations" | grep -qx "$n"; then
        echo "$file:$line: \"$ref\": no eq. $n in docs/design.md §4.2"
      fi
    done
  done
  # Links to a heading of docs/design.md.
  grep -no 'design\.md#[^)> ]*' "$file" | while IFS=: read -r line ref; do
    anchor=${ref#design.md#}
    if ! printf '%s\n' "$anchors" | grep -qxF "$anchor"; then
      echo "$file:$line: $ref is no heading of docs/design.md"
    fi
  done
  # "design notes" without the file that holds them.
  grep -ni 'design notes' "$file" | grep -v 'docs/design\.md' | while IFS=: read -r line _; do
    echo "$file:$line: \"design notes\" without docs/design.md"
  done
done >"${TMPDIR:-/tmp}/design_references.$$"
report="${TMPDIR:-/tmp}/design_references.$$"
if [ -s "$report" ]; then
  cat "$report"
  echo "$(wc -l <"$report") unresolved design reference(s)"
  rm -f "$report"
  exit 1
fi
rm -f "$report"
echo "every design reference resolves to docs/design.md ($(printf '%s\n' "$sections" | wc -l) sections, $(printf '%s\n' "$equations" | wc -l) equations)"
