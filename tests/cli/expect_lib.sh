# Shared by the bad-input tests (sourced): `bin` holds the tools, `dir` is a scratch folder
# whose out* entries are what a tool wrote. expect_tool TOOL STATUS PATTERN -- ARGS... runs the
# tool and counts a pass when it exits with STATUS, its stderr matches PATTERN and, unless it
# succeeded, it left no output behind.
fail=0
pass=0

expect_tool() {
  local tool=$1 want=$2 pattern=$3
  shift 4
  local err status
  err=$("$bin/$tool" "$@" 2>&1 >/dev/null)
  status=$?
  if [ "$status" -ne "$want" ] || ! grep -q -- "$pattern" <<<"$err"; then
    echo "FAIL: $tool $* -> status $status (want $want), stderr: $err"
    fail=$((fail + 1))
  elif [ "$want" -ne 0 ] && ls "$dir"/out* >/dev/null 2>&1; then
    echo "FAIL: $tool $* left output behind: $(ls "$dir")"
    fail=$((fail + 1))
  else
    pass=$((pass + 1))
  fi
  rm -rf "$dir"/out*
}
