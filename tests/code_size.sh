#!/bin/sh
# Routines a person can hold in their head: no source file and no function
# over its limit.
#
#   tests/code_size.sh [ROOT]          exit 1 and list every file or function over its limit
#   tests/code_size.sh --list [ROOT]   list every function of 60 lines or more, longest first
#   tests/code_size.sh --selftest      check this script on two fixtures
#
# Scans every git-tracked *.cpp and *.hpp under src/ namelist/ compare/ tests/
# bench/ of ROOT (default: the repository holding this script). The rules:
#   * a file has at most MAX_FILE_LINES lines;
#   * a function's body has at most MAX_FUNCTION_LINES lines, counted from the
#     line of its opening brace to the line of its closing brace, both
#     included. A function body is what the layout of .clang-format
#     (BraceWrapping AfterFunction) gives every function defined at namespace
#     scope: a line holding only "{" at column 0 opens it (the signature ends
#     on the line before), the next line holding only "}" at column 0 closes it.
#     Functions defined inside a class body, lambdas and blocks are indented,
#     so they count as part of the function around them or not at all: a
#     member longer than the limit is to be defined out of its class.
# Each finding is printed as FILE:LINE: what, limit. Exit 77 (ctest's skip)
# when ROOT is not a git work tree. Needs only sh, git and awk.
set -eu

# The two limits, here and nowhere else.
MAX_FILE_LINES=600
MAX_FUNCTION_LINES=80

mode=check
case "${1:-}" in
--list) mode=list; shift ;;
--selftest) mode=selftest; shift ;;
esac

# The measure: for each file (FILENAME, FNR from awk) its length, and each
# function's length and signature (the last line at column 0 before its "{",
# i.e. the first line of a signature that wraps). Prints "FILE:LINE: ..." for each finding over a limit (mode check)
# or each function of 60 lines or more (mode list), then "COUNT n".
measure='
BEGIN { found = 0 }
FNR == 1 && NR > 1 { end_file() }
FNR == 1 { file = FILENAME; open = 0; sig = ""; sig_line = 0 }
{ lines = FNR }
$0 == "{" && !open { open = FNR; name = sig; name_line = sig_line; next }
$0 == "}" && open {
    n = FNR - open + 1
    if (mode == "list" && n >= 60) { printf "%4d %s:%d: %s\n", n, file, name_line, name; found++ }
    if (mode == "check" && n > maxfn) {
        printf "%s:%d: function %s has %d lines; allowed at most %d\n", file, name_line, name, n, maxfn
        found++
    }
    open = 0; next
}
!open && $0 !~ /^[ \t]*$/ && $0 !~ /^[ \t]*\/\// {
    if ($0 ~ /^[^ \t]/) { sig = $0; sig_line = FNR }
}
END { if (NR > 0) end_file(); print "COUNT " found }
function end_file() {
    if (mode == "check" && lines > maxfile) {
        printf "%s:%d: file has %d lines; allowed at most %d\n", file, lines, lines, maxfile
        found++
    }
}
'

# report ROOT MODE: the findings for the tracked sources of ROOT; exit 1 on
# any in mode check.
report() {
    root=$1
    if ! git -C "$root" rev-parse --is-inside-work-tree > /dev/null 2>&1; then
        echo "code_size.sh: $root is not a git work tree; SKIPPED"; return 77
    fi
    files=$(cd "$root" && git ls-files -- 'src/*.cpp' 'src/*.hpp' 'namelist/*.cpp' \
        'namelist/*.hpp' 'compare/*.cpp' 'compare/*.hpp' 'tests/*.cpp' 'tests/*.hpp' \
        'bench/*.cpp' 'bench/*.hpp')
    if [ -z "$files" ]; then
        echo "code_size.sh: no tracked sources under $root"; return 1
    fi
    # shellcheck disable=SC2086 # the file names hold no blanks (git ls-files)
    out=$(cd "$root" && awk -v mode="$2" -v maxfile=$MAX_FILE_LINES \
        -v maxfn=$MAX_FUNCTION_LINES "$measure" $files)
    count=${out##*COUNT }
    body=${out%COUNT*}
    if [ "$2" = list ]; then
        printf '%s' "$body" | sort -rn
        echo "code_size.sh: $count functions of 60 lines or more (limit $MAX_FUNCTION_LINES)"
        return 0
    fi
    printf '%s' "$body"
    if [ "$count" -ne 0 ]; then
        echo "code_size.sh: $count over the limits (files $MAX_FILE_LINES lines," \
            "functions $MAX_FUNCTION_LINES lines; listed above)"
        return 1
    fi
    echo "code_size.sh: every file within $MAX_FILE_LINES lines," \
        "every function within $MAX_FUNCTION_LINES"
}

# Two fixtures: a good tree (a function of exactly MAX_FUNCTION_LINES lines,
# a file of exactly MAX_FILE_LINES, a long member inside a class, a long
# untracked file, a long file outside the scanned directories) must pass; a
# bad one (a function one line over, a file one line over) must give exactly
# its two findings.
selftest() {
    dir=$(mktemp -d)
    trap 'rm -rf "$dir"' EXIT
    mkdir -p "$dir/good/src" "$dir/good/docs" "$dir/bad/src" "$dir/bad/tests"
    # body LINES: a function "int fNAME()" whose braces span LINES lines.
    body() {
        printf 'int f%s()\n{\n' "$1"
        i=2
        while [ "$i" -lt "$2" ]; do echo "    ++x;"; i=$((i + 1)); done
        printf '}\n'
    }
    filler() { i=0; while [ "$i" -lt "$1" ]; do echo "// line"; i=$((i + 1)); done; }
    body fits $MAX_FUNCTION_LINES > "$dir/good/src/a.cpp"
    {
        printf 'struct S {\n    void m()\n    {\n'
        filler $((MAX_FUNCTION_LINES + 5)) | sed 's/^/        /'
        printf '    }\n};\n'
    } > "$dir/good/src/member.hpp"
    filler $MAX_FILE_LINES > "$dir/good/src/full.cpp"
    filler $((MAX_FILE_LINES + 1)) > "$dir/good/docs/long.cpp"
    filler $((MAX_FILE_LINES + 1)) > "$dir/good/src/untracked.cpp"
    { echo "// a comment"; body over $((MAX_FUNCTION_LINES + 1)); } > "$dir/bad/src/b.cpp"
    filler $((MAX_FILE_LINES + 1)) > "$dir/bad/tests/long.hpp"
    for repo in good bad; do
        (cd "$dir/$repo" && git init -q . 2> /dev/null && git add -A)
    done
    (cd "$dir/good" && git rm -q --cached src/untracked.cpp)
    expected="src/b.cpp:2: function int fover() has $((MAX_FUNCTION_LINES + 1)) lines; allowed at most $MAX_FUNCTION_LINES
tests/long.hpp:$((MAX_FILE_LINES + 1)): file has $((MAX_FILE_LINES + 1)) lines; allowed at most $MAX_FILE_LINES
code_size.sh: 2 over the limits (files $MAX_FILE_LINES lines, functions $MAX_FUNCTION_LINES lines; listed above)"
    failed=0
    if ! good=$(report "$dir/good" check); then
        echo "selftest: the good fixture was rejected:"; echo "$good"; failed=1
    fi
    bad_status=0
    bad=$(report "$dir/bad" check) || bad_status=$?
    if [ "$bad_status" -ne 1 ] || [ "$bad" != "$expected" ]; then
        echo "selftest: the bad fixture gave status $bad_status and"; echo "$bad"
        echo "selftest: instead of status 1 and"; echo "$expected"; failed=1
    fi
    [ "$failed" -eq 0 ] &&
        echo "code_size.sh selftest: good fixture accepted, bad fixture's 2 findings reported"
    return $failed
}

case $mode in
selftest) selftest ;;
*) report "${1:-$(dirname "$0")/..}" "$mode" ;;
esac
