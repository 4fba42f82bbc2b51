#!/bin/sh
# tests.exported_symbols: a shared library of ominus exports its public API
# and nothing else.  Each dynamic symbol it defines, demangled, must be a
# function or object of namespace ominus named without template arguments
# (the API has no templates; an instance of one, ours or Eigen's, names its
# return type first), and not in ominus::detail or ominus::impl; no Eigen::,
# std::, boost:: or SLEEF symbol.  Symbols of the C++ runtime's own that
# every shared library defines (none today) would go in ALLOW_FILE.
#   exported_symbols.sh ALLOW_FILE LIBRARY...
set -eu
allow=$1
shift
status=0
for library in "$@"; do
  symbols=$(nm -D --defined-only --demangle "$library" | sed 's/^[0-9a-fA-F]* [A-Za-z] //')
  [ -n "$symbols" ] || { echo "FAIL: $library exports nothing"; status=1; continue; }
  name='[A-Za-z_][A-Za-z0-9_]*'
  api="^ominus::($name::)*(~?$name|operator\\(\\))(\\(.*\\))?( const)?\$"
  bad=$(printf '%s\n' "$symbols" | grep -Ev "$api" | grep -vxFf "$allow" || true)
  internal=$(printf '%s\n' "$symbols" | grep -E '^ominus::(detail|impl)::' || true)
  if [ -n "$bad$internal" ]; then
    echo "FAIL: $(basename "$library") exports symbols outside the public API:"
    printf '%s\n' "$bad" "$internal" | grep . | cut -c 1-200
    status=1
  else
    echo "$(basename "$library"): $(printf '%s\n' "$symbols" | wc -l) symbols, all of the public API"
  fi
done
exit $status
