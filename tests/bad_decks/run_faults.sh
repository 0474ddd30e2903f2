#!/usr/bin/env bash
# Faults through the real binary: numerical failures, output that cannot be
# written, bad command lines, a large wheel. One scenario per CTest test:
#   run_faults.sh MISTFLUT TESTS_DIR SCENARIO
# Exit 0 pass, 1 fail, 77 skipped (CTest SKIP_RETURN_CODE). Every scenario also
# checks that nothing is written where it must not be: README "Running" promises
# "no output file written" for exit statuses 2 and 3.
set -u
bin=$1
tests=$2
scenario=$3
tmp=$(mktemp -d)
trap 'chmod -R u+w "$tmp" 2>/dev/null; rm -rf "$tmp"' EXIT
cd "$tmp" || exit 1
fail=0
bad() { echo "FAIL $scenario: $*"; fail=$((fail + 1)); }

# run EXPECTED_STATUS ARGS...: runs mistflut, stdout to out.txt, stderr to err.txt.
run() {
    local want=$1; shift
    "$bin" "$@" >out.txt 2>err.txt </dev/null
    rc=$?
    [ "$rc" = "$want" ] || bad "exit status $rc, expected $want (mistflut $*): $(head -c 300 err.txt)"
}
# stderr_is TEXT: stderr is exactly TEXT and a newline.
stderr_is() {
    printf '%s\n' "$1" >want.txt
    cmp -s want.txt err.txt || { bad "stderr differs"; diff want.txt err.txt | head -6; }
}
# stderr_has TEXT: stderr contains TEXT (for messages holding printed numbers).
stderr_has() { grep -qF -- "$1" err.txt || bad "stderr lacks '$1': $(head -c 300 err.txt)"; }
no_stdout() { [ ! -s out.txt ] || bad "stdout not empty: $(head -c 200 out.txt)"; }
# empty_dir DIR: DIR exists and holds nothing (no file, no temporary).
empty_dir() {
    [ -d "$1" ] || { bad "$1 vanished"; return; }
    [ -z "$(ls -A "$1")" ] || bad "$1 not empty: $(ls -A "$1" | head -5 | tr '\n' ' ')"
}

# A good case: no coupling, so the deck layer and every routine accept it.
cat >good.deck <<'EOF'
FOUR BLADES, NO COUPLING
&CASE NBLADE = 4, FREF = 100., IAERO = 0, IMECH = 0, GAMMA = 0.01, -0.01, 0.02, 0,
      DPI = 4*0.001 /
EOF
# Twelve blades with supplied coefficients: a 20 kB listing, CSV files under 5 kB.
cat >twelve.deck <<'EOF'
TWELVE BLADES, SUPPLIED CMETA
&CASE NBLADE = 12, FREF = 100., IAERO = 2, RFREQ = 1.5, AMU = 0.8, IVEC = 2,
      CMETA = 12*(0.1,-0.05), GAMMA = 6*0.02, 6*-0.02, DPI = 12*0.001 /
EOF
# Case 2 characterises the ring exactly on its n = 2 frequency, eq. (6) with
# KSUPP = 0: lam_2^2 = EI 4 3 / (m R (R^2 + 4 r^2)) = 12000 / (2 0.5 0.2504),
# f = sqrt(lam_2^2) / (2 pi) = 34.841239136929367 Hz (python, 17 digits), so
# C_2 = 1/(lam_2^2 - w^2) is singular and ring.cpp must throw NumericalFailure
# naming n = 2 (its 1e-9 relative tolerance holds the last-digit rounding).
cat >resonance.deck <<'EOF'
FOUR BLADES, NO COUPLING
&CASE NBLADE = 4, FREF = 100., IAERO = 0, IMECH = 0 /
RING ON ITS N=2 FREQUENCY
&CASE NBLADE = 12, FREF = 100., IAERO = 0,
      IMECH = 2, EIRING = 1000., RRING = 0.5, RGYR = 0.01, RMASS = 2.,
      KSUPP = 0., KBLADE = 5000., FRING = 34.841239136929367 /
EOF
# Case 2: C_M(eta) = 1e308 is finite and accepted by the deck layer, but the
# aerodynamic term (mu/lam^2) E C E^-1 with mu = 1e10 overflows to Inf in Z:
# flutter.cpp must refuse the non-finite entry (exit 3), not hand it to zgeev
# and print NaN.
cat >overflow.deck <<'EOF'
FOUR BLADES, NO COUPLING
&CASE NBLADE = 4, FREF = 100., IAERO = 0, IMECH = 0 /
HUGE CMETA
&CASE NBLADE = 2, FREF = 100., IAERO = 2, RFREQ = 1., AMU = 1e10,
      CMETA(1) = (1d308,0.), CMETA(2) = (1d308,0.) /
EOF

case "$scenario" in
numerical_ring_resonance)
    # Exit 3 naming case 2 and the harmonic; case 1 was fine but nothing of it
    # is written (main computes every case before writing any). Same message
    # for 1 and 2 threads: main rethrows the first failure in case order.
    for threads in 1 2; do
        mkdir -p "csv$threads"
        run 3 --threads "$threads" -o "listing$threads.lst" --csv "csv$threads" resonance.deck
        stderr_has "mistflut: numerical failure: case 2 (RING ON ITS N=2 FREQUENCY): ring_influence: "
        stderr_has "of harmonic n = 2"
        no_stdout
        empty_dir "csv$threads"
        [ ! -e "listing$threads.lst" ] || bad "listing written"
        cp err.txt "err$threads.txt"
    done
    cmp -s err1.txt err2.txt || bad "message depends on the thread count"
    ;;
numerical_overflow)
    mkdir csv
    run 3 -o listing.lst --csv csv overflow.deck
    stderr_has "mistflut: numerical failure: case 2 (HUGE CMETA): flutter_eigen: "
    stderr_has "is not finite"
    no_stdout
    empty_dir csv
    [ ! -e listing.lst ] || bad "listing written"
    grep -qiw "nan" err.txt && bad "NaN in the message"
    ;;
good_then_bad_decks)
    # Two decks on the command line: the good one is read and validated, the
    # second is bad input; main validates every deck before computing, so the
    # message is the second deck's and nothing is written.
    mkdir csv
    cp "$tests/bad_decks/nl_mach_one.deck" second.deck
    run 2 -o listing.lst --csv csv good.deck second.deck
    stderr_is "second.deck:3:14: error: MACH = 1 is out of range; allowed 0 <= MACH < 1"
    no_stdout; empty_dir csv
    [ ! -e listing.lst ] || bad "listing written"
    # The good deck alone must pass, or this test proves nothing.
    run 0 -o listing.lst --csv csv good.deck
    [ -s listing.lst ] || bad "good deck alone wrote no listing"
    ;;
listing_missing_dir)
    run 2 -o "$tmp/nodir/listing.lst" good.deck
    stderr_is "$tmp/nodir/listing.lst: error: -o: directory $tmp/nodir does not exist"
    no_stdout
    [ ! -e nodir ] || bad "nodir created"
    # A directory where no file can be made, root included (/proc: the reason is
    # the kernel's, so only the wording before it is fixed), is found before
    # anything is computed, as are empty paths.
    if [ -d /proc/self ]; then
        run 2 -o /proc/mistflut-listing.lst good.deck
        stderr_has "/proc/mistflut-listing.lst: error: -o: directory /proc is not writable: "
        no_stdout
    fi
    run 2 -o "" good.deck
    stderr_is "mistflut: error: -o (--listing) is given an empty path; allowed a file or directory name"
    run 2 --csv "" good.deck
    stderr_is "mistflut: error: --csv is given an empty path; allowed a file or directory name"
    run 2 --plot "" good.deck
    stderr_is "mistflut: error: --plot is given an empty path; allowed a file or directory name"
    no_stdout
    ;;
listing_is_dir)
    # An existing directory as the listing: refused before computing, exit 2.
    mkdir adir csv
    run 2 -o adir --csv csv good.deck
    stderr_is "adir: error: -o: is a directory; allowed a file name"
    no_stdout; empty_dir adir; empty_dir csv
    ;;
csv_missing_dir)
    # --csv and --plot create their directory and its parents (as mkdir -p).
    # A run that fails (here on a bad deck) leaves none of them behind.
    cp "$tests/bad_decks/nl_mach_one.deck" bad.deck
    run 2 -o listing.lst --csv "$tmp/new/a/b" good.deck bad.deck
    stderr_has "bad.deck:3:14: error: MACH = 1"
    [ ! -e new ] || bad "new/ left by a failed run: $(find new | tr '\n' ' ')"
    [ ! -e listing.lst ] || bad "listing written"
    run 0 -o listing.lst --csv "$tmp/new/a/b" good.deck
    [ -s new/a/b/case01_eigenvalues.csv ] || bad "no case01_eigenvalues.csv in new/a/b"
    [ -s listing.lst ] || bad "no listing"
    ;;
csv_not_a_dir)
    # A regular file where the directory or one of its parents should be:
    # mkdir's own reasons (EEXIST, ENOTDIR), under "cannot create".
    : >afile
    run 2 -o listing.lst --csv afile good.deck
    stderr_is "afile: error: --csv: cannot create the directory: File exists"
    no_stdout
    run 2 -o listing.lst --csv afile/sub/dir good.deck
    stderr_is "afile/sub/dir: error: --csv: cannot create the directory: Not a directory"
    [ ! -e listing.lst ] || bad "listing written"
    [ ! -s afile ] || bad "afile written"
    ;;
csv_read_only)
    # A directory without write permission. Root bypasses permission bits, so
    # as root the run is made as 'nobody' (setpriv) on a 0555 directory that
    # nobody owns: only the missing write bit refuses it. The binary must be
    # reachable by nobody; if not (a private checkout), skip rather than fail
    # for the wrong reason.
    mkdir ro; chmod 0555 ro
    as=()
    if [ "$(id -u)" = 0 ]; then
        command -v setpriv >/dev/null || { echo "SKIP: root without setpriv"; exit 77; }
        as=(setpriv --reuid=65534 --regid=65534 --clear-groups)
        chown 65534:65534 ro; chmod 0755 "$tmp"; chmod 0644 good.deck
        "${as[@]}" "$bin" --version >/dev/null 2>&1 ||
            { echo "SKIP: $bin not executable by uid 65534"; exit 77; }
        "${as[@]}" test -w ro && { bad "ro is writable by uid 65534: the test proves nothing"; }
    fi
    "${as[@]}" "$bin" --csv ro good.deck >out.txt 2>err.txt </dev/null
    rc=$?
    [ "$rc" = 2 ] || bad "exit status $rc, expected 2"
    stderr_is "ro: error: --csv: the directory is not writable: creating a file there failed: Permission denied"
    no_stdout; empty_dir ro
    ;;
same_file_outputs)
    # No output may be the same file as an input deck (same device and inode,
    # so hard and symbolic links count): exit 2, the deck intact, nothing
    # written. stat() follows a symlink to its target, so soft.lst is the deck.
    cp good.deck victim.nml; cp good.deck pristine
    ln victim.nml hard.lst; ln -s victim.nml soft.lst
    for out in victim.nml hard.lst soft.lst; do
        run 2 -o "$out" victim.nml
        stderr_is "$out: error: output would overwrite the input deck victim.nml"
        no_stdout
        cmp -s victim.nml pristine || bad "-o $out changed the deck"
    done
    # The deck read from standard input when that is the file itself.
    "$bin" -o victim.nml - <victim.nml >out.txt 2>err.txt
    rc=$?
    [ "$rc" = 2 ] || bad "-o victim.nml - <victim.nml: exit status $rc, expected 2"
    stderr_is "victim.nml: error: output would overwrite the input deck <stdin>"
    cmp -s victim.nml pristine || bad "-o of standard input changed the deck"
    # A CSV table named like the deck in --csv . : refused before anything is
    # written, so the listing (-o) is not written either.
    mkdir t; cp good.deck t/case01_eigenvalues.csv; cp good.deck t/pristine
    (cd t && "$bin" -o listing.lst --csv . case01_eigenvalues.csv >../out.txt 2>../err.txt)
    rc=$?
    [ "$rc" = 2 ] || bad "--csv . over the deck: exit status $rc, expected 2"
    stderr_is "./case01_eigenvalues.csv: error: output would overwrite the input deck case01_eigenvalues.csv"
    cmp -s t/case01_eigenvalues.csv t/pristine || bad "--csv . changed the deck"
    [ "$(ls t | tr '\n' ' ')" = "case01_eigenvalues.csv pristine " ] || bad "t/ holds $(ls t)"
    # A picture gnuplot would draw (caseNN_<what>.svg, plots.hpp) is an output too.
    mkdir p; cp good.deck p/case01_eigen_locus.svg
    run 2 --plot p p/case01_eigen_locus.svg
    stderr_is "p/case01_eigen_locus.svg: error: output would overwrite the input deck p/case01_eigen_locus.svg"
    [ "$(ls p)" = case01_eigen_locus.svg ] || bad "p/ holds $(ls p)"
    # The listing and a table naming one file (spelled differently): exit 2.
    mkdir c
    run 2 -o ./c/../c/case01_modes.csv --csv c good.deck
    stderr_is "./c/../c/case01_modes.csv: error: -o: the same file as the table c/case01_modes.csv"
    empty_dir c
    # The listing named like a picture gnuplot will draw: gnuplot would replace
    # it after the run, so it is refused like a table.
    run 2 --plot q -o q/case01_eigen_locus.png good.deck
    stderr_is "q/case01_eigen_locus.png: error: -o: the same file as the picture q/case01_eigen_locus.png"
    [ ! -e q ] || bad "q/ left behind by a failed run"
    # Outputs beside the deck, not it, are written (else the above proves nothing).
    run 0 -o other.lst --csv t victim.nml
    [ -s other.lst ] && [ -s t/case01_modes.csv ] || bad "the good run wrote nothing"
    ;;
abbreviations)
    # Long options must be spelled out: boost's allow_guessing is off, so a
    # prefix of one option (--thread for --threads) is unrecognised, exit 2.
    for opt in --thread --list --conv --quie --vers --cs --plo --nco; do
        run 2 "$opt" 2 good.deck
        stderr_is "mistflut: error: unrecognised option '$opt'
(mistflut --help lists the options)"
        no_stdout
    done
    # The full spellings are accepted.
    run 0 --threads 2 --converged --quiet --ncoll 5 --listing full.lst good.deck
    [ -s full.lst ] || bad "the full spellings wrote no listing"
    ;;
plot_missing_dir)
    # --plot creates its directory and parents like --csv; gnuplot draws there.
    command -v gnuplot >/dev/null || { echo "SKIP: no gnuplot"; exit 77; }
    # With --csv as well, the tables are built once and both directories get
    # the same bytes.
    run 0 -o listing.lst --plot new/a/b --csv new/csv good.deck
    [ -s new/a/b/case01_eigen_locus.png ] || bad "no picture in new/a/b: $(ls -R new | head -5)"
    [ -s new/a/b/case01_eigenvalues.csv ] || bad "no table beside the scripts in new/a/b"
    n=0
    for t in new/csv/*.csv; do
        cmp -s "$t" "new/a/b/${t##*/}" || bad "${t##*/} differs between --csv and --plot"
        n=$((n + 1))
    done
    [ "$n" -ge 3 ] || bad "only $n tables in new/csv"
    ;;
dir_cannot_create)
    # "cannot create": mkdir fails. A regular file among the parents gives
    # ENOTDIR; a name under /proc cannot be made by anyone, root included
    # (ENOENT for root here; the reason is mkdir's, so only the wording before
    # it is fixed).
    : >afile
    run 2 --csv afile/sub good.deck
    stderr_is "afile/sub: error: --csv: cannot create the directory: Not a directory"
    run 2 --plot afile/sub good.deck
    stderr_is "afile/sub: error: --plot: cannot create the directory: Not a directory"
    no_stdout
    # --csv made/x is created, then --plot fails: made/ is removed again, so
    # a failed run leaves no directory behind either.
    run 2 --csv made/x --plot afile/sub good.deck
    stderr_is "afile/sub: error: --plot: cannot create the directory: Not a directory"
    [ ! -e made ] || bad "made/ left behind by a failed run"
    [ -d /proc/self ] || { echo "SKIP: no /proc"; exit 77; }
    run 2 --csv "/proc/mistflut-test-$$/a/b" good.deck
    stderr_has "/proc/mistflut-test-$$/a/b: error: --csv: cannot create the directory: "
    no_stdout
    ;;
dir_not_writable)
    # "not writable": the directory exists but an empty file cannot be created
    # in it (run.cpp tries one and removes it). Root bypasses permission bits
    # (csv_read_only covers those as uid 65534), so two other refusals:
    # /sys refuses new files to everyone, root included (EACCES on sysfs, EROFS
    # where it is mounted read-only), so only the wording before the reason is
    # fixed; and, as root, a read-only bind mount in a private mount namespace
    # (unshare -m; a read-only file system refuses root too, EROFS). chattr +i
    # needs a file system supporting it and a mount needs privileges, so the
    # second part is skipped (with a note) when not root or without unshare.
    if [ -d /sys ]; then
        run 2 --csv /sys good.deck
        stderr_has "/sys: error: --csv: the directory is not writable: "
        no_stdout
        ls -a /sys | grep -q mistflut-probe && bad "probe file left in /sys"
    fi
    if [ "$(id -u)" = 0 ] && unshare -m true 2>/dev/null; then
        mkdir rodir
        unshare -m sh -c 'mount --bind rodir rodir && mount -o remount,bind,ro rodir &&
                          exec "$0" --plot rodir good.deck' "$bin" >out.txt 2>err.txt </dev/null
        rc=$?
        [ "$rc" = 2 ] || bad "read-only bind mount: exit status $rc, expected 2"
        stderr_is "rodir: error: --plot: the directory is not writable: creating a file there failed: Read-only file system"
        no_stdout; empty_dir rodir
    else
        echo "note: not root or no unshare -m: the read-only mount part is skipped"
    fi
    ;;
progress_terminal)
    # Progress on standard error only when it is a terminal and the run takes
    # over 2 s (run.hpp); script(1) gives the run a pseudo-terminal. mc.deck:
    # 3000 Monte Carlo samples of 64 blades, about 4.6 s on one thread here,
    # well past the 2 s; on a machine fast enough to finish in under 2.5 s the
    # scenario would prove nothing and skips. Three runs at once: stderr on a
    # terminal (progress expected), the same with --quiet (none), stderr on a
    # file (none). The listings must be identical and free of progress text.
    command -v script >/dev/null || { echo "SKIP: no script(1)"; exit 77; }
    cat >mc.deck <<'DECK'
MONTE CARLO, 64 BLADES, SUPPLIED CMETA
&CASE NBLADE = 64, FREF = 100., IAERO = 2, RFREQ = 1.5, AMU = 0.8, IVEC = 0,
      CMETA = 64*(0.1,-0.05), DPI = 64*0.001, NMC = 3000, SIGMAF = 0.01 /
DECK
    q=$(printf '%q' "$bin")
    start=$(date +%s%N)
    script -qec "$q --threads 1 -o tty.lst mc.deck" /dev/null >tty.txt 2>&1 </dev/null &
    script -qec "$q --threads 1 --quiet -o quiet.lst mc.deck" /dev/null >quiet.txt 2>&1 \
        </dev/null &
    "$bin" --threads 1 -o file.lst mc.deck >out.txt 2>err.txt </dev/null
    wait
    took_ms=$((($(date +%s%N) - start) / 1000000))
    [ "$took_ms" -ge 2500 ] || { echo "SKIP: the runs took $took_ms ms, under 2.5 s"; exit 77; }
    grep -aq "Monte Carlo samples [0-9]*/3000; about [0-9].* left" tty.txt ||
        bad "no progress on the terminal: $(head -c 200 tty.txt | cat -v)"
    [ ! -s quiet.txt ] || bad "--quiet printed: $(head -c 200 quiet.txt | cat -v)"
    [ ! -s err.txt ] || bad "progress on a file: $(head -c 200 err.txt | cat -v)"
    no_stdout
    cmp -s tty.lst quiet.lst && cmp -s tty.lst file.lst || bad "the listings differ"
    grep -q $'[\r\x1b]' tty.lst && bad "control characters in the listing"
    grep -q "END OF LISTING, 1 CASE" tty.lst || bad "listing incomplete"
    ;;
disk_full_device)
    # -o onto /dev/full: every write fails with ENOSPC, a true disk-full. The
    # listing path is a symlink in $tmp to /dev/full: main.cpp sees a device
    # and writes it in place; a binary that instead wrote "PATH.tmp.PID" and
    # renamed it into place (as main.cpp did before) replaces only the symlink
    # -- run as root with -o /dev/full itself, it replaced the device node.
    # Expected: exit 2 naming the path, the symlink intact, no temporary beside
    # it, and the CSV temporaries written before it removed again (csv empty).
    [ -c /dev/full ] || { echo "SKIP: no /dev/full"; exit 77; }
    ln -s /dev/full full
    mkdir csv
    run 2 -o full --csv csv good.deck
    stderr_is "full: error: writing failed: No space left on device"
    no_stdout; empty_dir csv
    [ -L full ] || bad "the symlink to /dev/full was replaced"
    ls full.tmp.* >/dev/null 2>&1 && bad "temporary left: $(ls full.tmp.*)"
    # Standard output on /dev/full: the listing cannot be written, exit 2 (it
    # was 0 before: std::cout failed silently).
    "$bin" good.deck >/dev/full 2>err.txt </dev/null
    rc=$?
    [ "$rc" = 2 ] || bad "stdout on /dev/full: exit status $rc, expected 2"
    stderr_is "<stdout>: error: writing the listing failed: No space left on device"
    ;;
disk_full_file)
    # A regular file that cannot be written whole: RLIMIT_FSIZE (ulimit -f, 8 KiB
    # in bash's 1024-byte units) with SIGXFSZ ignored makes write() fail with
    # EFBIG once the temporary reaches 8 KiB, as a full disk fails mid-file.
    # twelve.deck's listing is 20 kB and its CSV files under 5 kB, and the map
    # of outputs is written in name order, so a_csv/* are written whole first
    # and z.lst fails part way: all temporaries must go, nothing be renamed.
    # (A tmpfs of 64 kB would need a mount as root: fragile in CI, and not more
    # faithful, since the failing call is the same write().)
    mkdir a_csv
    ( trap '' XFSZ; ulimit -f 8; exec "$bin" -o "$tmp/z.lst" --csv "$tmp/a_csv" twelve.deck ) \
        >out.txt 2>err.txt </dev/null
    rc=$?
    [ "$rc" = 2 ] || bad "exit status $rc, expected 2"
    stderr_is "$tmp/z.lst: error: writing failed: File too large"
    no_stdout; empty_dir a_csv
    ls z.lst* >/dev/null 2>&1 && bad "listing or its temporary left: $(ls z.lst*)"
    # Without the limit the same run succeeds: the failure above is the limit's.
    run 0 -o "$tmp/z.lst" --csv "$tmp/a_csv" twelve.deck
    [ "$(wc -c <z.lst)" -gt 8192 ] || bad "listing not larger than the limit: test proves nothing"
    ;;
options)
    # Bad command lines: exit 2, a message naming the option, nothing on stdout.
    # Exact texts: main.cpp's own, or boost::program_options' (Debian 12, 1.74).
    run 2 --bogus good.deck
    stderr_is $'mistflut: error: unrecognised option \'--bogus\'\n(mistflut --help lists the options)'
    no_stdout
    run 2 --threads 0 good.deck
    stderr_is "mistflut: error: --threads 0 is outside the allowed range 1..1024"
    no_stdout
    run 2 --threads -3 good.deck
    stderr_is "mistflut: error: --threads -3 is outside the allowed range 1..1024"
    # Above max_threads (1024, main.cpp): refused. 100000 threads with
    # NMC = 200000 used to abort (std::thread threw, "terminate called").
    run 2 --threads 100000 good.deck
    stderr_is "mistflut: error: --threads 100000 is outside the allowed range 1..1024"
    no_stdout
    run 2 --threads abc good.deck
    stderr_has "'--threads' is invalid"
    run 2 --ncoll 1 good.deck
    stderr_is "mistflut: error: --ncoll 1 is outside the allowed range 2..50"
    run 2 --ncoll 51 good.deck
    stderr_is "mistflut: error: --ncoll 51 is outside the allowed range 2..50"
    run 2
    stderr_is "mistflut: error: no deck given (mistflut --help)"
    # Standard input can be read once: a second '-' would read an empty deck.
    run 2 - good.deck -
    stderr_is "mistflut: error: standard input (-) is given 2 times; allowed '-' once among the decks (standard input can be read only once)"
    no_stdout
    # An option without its value is named as typed and in its other form
    # (boost names only the long one, '--listing' for a bare -o), with what
    # it takes; likewise an option given twice.
    for opt in -o --listing; do
        run 2 good.deck "$opt"
        stderr_is "mistflut: error: -o (--listing) is given no FILE; allowed -o FILE or --listing FILE
(mistflut --help lists the options)"
        no_stdout
    done
    run 2 good.deck --csv
    stderr_is "mistflut: error: --csv is given no DIR; allowed --csv DIR
(mistflut --help lists the options)"
    # An option word where a path belongs: boost takes it as the path ("-o
    # --csv x deck" used to write the listing to a file named --csv, no CSV).
    run 2 -o --csv x good.deck
    stderr_is "mistflut: error: -o (--listing) is given '--csv', which reads as an option; allowed a file or directory name (one beginning with '-' as ./--csv)"
    no_stdout
    [ ! -e ./--csv ] || bad "a file named --csv was written"
    run 2 --plot --csv x good.deck
    stderr_is "mistflut: error: --plot is given '--csv', which reads as an option; allowed a file or directory name (one beginning with '-' as ./--csv)"
    # The listing and the CSV directory on one path: refused before anything is
    # made (it used to create the directory, then call the listing one).
    run 2 -o same.out --csv same.out good.deck
    stderr_is "mistflut: error: -o (--listing) and --csv name the same path 'same.out'; allowed different paths (the listing is a file, --csv a directory)"
    [ ! -e same.out ] || bad "same.out was made"
    run 2 -o a.lst --listing b.lst good.deck
    stderr_is "mistflut: error: option '-o' or '--listing' cannot be specified more than once
(mistflut --help lists the options)"
    no_stdout
    run 2 missing.deck
    stderr_is "missing.deck: error: cannot read the deck: No such file or directory"
    mkdir adir
    run 2 adir
    stderr_is "adir: error: cannot read the deck: Is a directory"
    no_stdout
    # And the valid forms of the same options do run (else the above proves nothing).
    run 0 --threads 1 --ncoll 2 good.deck
    grep -q "END OF LISTING, 1 CASE" out.txt || bad "good run has no complete listing"
    run 0 --threads 1024 --ncoll 50 good.deck
    grep -q "END OF LISTING, 1 CASE" out.txt || bad "good run has no complete listing"
    ;;
stopped_by_sigterm)
    # A SIGTERM (a batch system's time limit) while the cases are computed: the
    # run ends by the signal (status 128 + 15 from the shell), and the --csv
    # directory and its parent that mistflut created are gone again (they were
    # empty: tables are written only once every case is computed), while the
    # directory that existed before the run is kept. 10^7 Monte Carlo samples
    # of 12 blades on one thread take minutes: the signal comes first.
    cat >long.deck <<'EOF'
TWELVE BLADES, TEN MILLION MONTE CARLO SAMPLES
&CASE NBLADE = 12, FREF = 100., IAERO = 2, RFREQ = 1.5, AMU = 0.8,
      CMETA = 12*(0.1,-0.05), NMC = 10000000, SIGMAF = 0.01 /
EOF
    mkdir pre
    "$bin" --threads 1 -q --csv pre/made/tables long.deck >out.txt 2>err.txt </dev/null &
    pid=$!
    for _ in $(seq 100); do [ -d pre/made/tables ] && break; sleep 0.1; done
    [ -d pre/made/tables ] || bad "--csv pre/made/tables was not created within 10 s"
    sleep 0.5
    kill -TERM "$pid"
    wait "$pid"
    rc=$?
    [ "$rc" = 143 ] || bad "exit status $rc, expected 143 (ended by SIGTERM)"
    [ ! -e pre/made ] || bad "pre/made left behind: $(ls -R pre | head -5 | tr '\n' ' ')"
    empty_dir pre
    no_stdout
    ;;
large_wheel)
    # NBLADE = 1000, no coupling (IAERO = 0, IMECH = 0): Z is diagonal, so every
    # eigenvalue is one blade's, frequency FREF sqrt(1 + gamma_k): 500 blades at
    # 100 sqrt(1.02) = 100.995 Hz and 500 at 100 sqrt(0.98) = 98.995 Hz, all
    # STABLE (DPI > 0). This runs the N x N assembly and zgeev end to end (4 s,
    # 77 MB here); NBLADE = 2000 (max_blades) takes 42 s of CPU and 290 MB, too
    # slow for every CI run (README, Hardening). NBLADE = 2001 is refused by the
    # deck layer (bad_decks/*nblade_too_many*, run_catalogue.sh).
    cat >large.deck <<'EOF'
NBLADE 1000, NO COUPLING, ALTERNATE MISTUNING
&CASE NBLADE = 1000, FREF = 100., IAERO = 0, IMECH = 0, IVEC = 0,
      GAMMA = 500*0.02, 500*-0.02, DPI = 1000*0.001 /
EOF
    run 0 -o large.lst large.deck
    grep -q "VERDICT: STABLE (0 OF 1000 EIGENVALUES WITH IM P < 0)" large.lst ||
        bad "verdict line missing or wrong"
    n_hi=$(grep -cE '^ +[0-9]+ .* 100\.995 .* STABLE ' large.lst)
    n_lo=$(grep -cE '^ +[0-9]+ .*  98\.995 .* STABLE ' large.lst)
    [ "$n_hi" = 500 ] && [ "$n_lo" = 500 ] || bad "eigenvalue rows: $n_hi at 100.995 Hz, $n_lo at 98.995 Hz, expected 500 each"
    grep -qiwE "nan|inf" large.lst && bad "NaN or Inf in the listing"
    grep -q "END OF LISTING, 1 CASE" large.lst || bad "listing incomplete"
    ;;
*)
    echo "unknown scenario $scenario"; exit 1 ;;
esac
[ "$fail" -eq 0 ] && echo "PASS $scenario"
[ "$fail" -eq 0 ]
