#!/usr/bin/env bash
# Builds the Sweep_mesher_3 documentation with plain doxygen and fails (exit 1) if doxygen
# printed any warning or error. The HTML goes to build-doc/html at the package root.
# Usage: bash doc/Sweep_mesher_3/build_doc.sh   (from any directory)
set -u
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
cd "$here" || exit 1

if ! command -v doxygen > /dev/null 2>&1; then
  echo "build_doc.sh: doxygen not found" >&2
  exit 1
fi

log="$(mktemp)"
trap 'rm -f "$log"' EXIT

doxygen Doxyfile > "$log" 2>&1
status=$?

# With QUIET = YES doxygen prints only warnings and errors; anything else is reported too.
if [ "$status" -ne 0 ] || [ -s "$log" ]; then
  cat "$log" >&2
  count="$(grep -c -E 'warning:|error:' "$log")"
  echo "build_doc.sh: doxygen exited with status $status and printed $count warning(s)/error(s)" >&2
  exit 1
fi
echo "build_doc.sh: documentation built without warnings in $(cd ../.. && pwd)/build-doc/html"
exit 0
