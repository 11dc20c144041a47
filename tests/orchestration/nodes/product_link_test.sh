#!/usr/bin/env bash
# The product nodes link no synthetic or evaluation code: no function or object the
# binaries define is one the given libraries define.
#   product_link_test.sh BINARY... -- LIBRARY...
set -euo pipefail
binaries=()
while [[ $# -gt 0 && "$1" != "--" ]]; do binaries+=("$1"); shift; done
shift
libraries=("$@")
[[ ${#binaries[@]} -gt 0 && ${#libraries[@]} -gt 0 ]] || { echo "usage: $0 BINARY... -- LIBRARY..." >&2; exit 2; }

# Text symbols and data the libraries define (weak ones, e.g. inline functions and template
# instances shared with the common libraries, prove nothing).
foreign=$(mktemp); trap 'rm -f "$foreign"' EXIT
nm --defined-only "${libraries[@]}" 2>/dev/null | awk 'NF == 3 && $2 ~ /^[TDBR]$/ {print $3}' | sort -u > "$foreign"
[[ -s "$foreign" ]] || { echo "no symbols in ${libraries[*]}" >&2; exit 2; }

status=0
for binary in "${binaries[@]}"; do
  linked=$(nm --defined-only "$binary" | awk 'NF == 3 && $2 ~ /^[TDBRtdbr]$/ {print $3}' | sort -u |
           comm -12 - "$foreign" | head -20)
  if [[ -n "$linked" ]]; then
    echo "FAIL: $(basename "$binary") links code of ${libraries[*]##*/}:" >&2
    c++filt <<< "$linked" >&2
    status=1
  else
    echo "ok: $(basename "$binary") defines none of the $(wc -l < "$foreign") symbols of the synthetic and evaluation libraries"
  fi
done
exit $status
