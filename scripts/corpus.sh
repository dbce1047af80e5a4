#!/bin/sh
# The whole quad-meshing corpus (issue 12, requirement 6): every closed genus >= 1 surface of ../shared/data and
# the generated ones, at 1000, 4000 and 16000 target quads; writes the table to Documentation/Corpus.md (between
# its markers, keeping the text around it) and exits 0 only when every run passes. Extra arguments go to
# scripts/corpus.py (e.g. --genera 1,2 or --timeout 300).
set -u
root=$(cd "$(dirname "$0")/.." && pwd)
cmesh=${CMESH:-$root/build/bin/cmesh}
work=${CORPUS_WORK:-$root/build/corpus-work}
table=$work/table.md
mkdir -p "$work"
/usr/bin/python3 "$root/scripts/corpus.py" --cmesh "$cmesh" --shared "$root/../shared/data" --genera 1,2,3 \
  --timeout 90 --work "$work" --table "$table" "$@"
status=$?
doc=$root/Documentation/Corpus.md
# Replace what lies between the markers with the new table; the page's prose stays as written.
if [ -f "$doc" ] && grep -q '<!-- corpus table -->' "$doc"; then
  /usr/bin/python3 - "$doc" "$table" <<'PY'
import re, sys
doc, table = sys.argv[1], open(sys.argv[2]).read()
text = open(doc).read()
text = re.sub(r"<!-- corpus table -->.*<!-- end corpus table -->",
              lambda m: "<!-- corpus table -->\n" + table + "<!-- end corpus table -->", text, flags=re.S)
open(doc, "w").write(text)
PY
else
  { echo "# Quad-meshing corpus"; echo; echo "<!-- corpus table -->"; cat "$table"; echo "<!-- end corpus table -->"; } > "$doc"
fi
exit $status
