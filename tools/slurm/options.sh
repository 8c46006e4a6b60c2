# tools/slurm/options.sh: what submit.sh and falsify.sh share, sourced after they set `script`
# (their name in messages): the messages, the checks, and the options of a job array
# (--shards, --cpus-per-task, --max-running, into shards, cpus and max_running).

die() { echo "$script: error: $*" >&2; exit 2; }
# the comment at the top of the script that sourced this, without its first line
usage() { awk 'NR > 1 && !/^#/ { exit } NR > 1 { sub(/^# ?/, ""); print }' "${BASH_SOURCE[1]}"; }
need() { [ -n "${!1:-}" ] || die "$1 is not set (e.g. $2); see --help"; }
is_count() { [[ $1 =~ ^[1-9][0-9]*$ ]]; }

shards=${SHARDS:-}
cpus=1
max_running=

# array_option OPTION VALUE...: takes an array option from the front (the caller shifts 2);
# fails for any other option
array_option() {
  case "$1" in
    --shards | --cpus-per-task | --max-running) [ $# -ge 2 ] || die "$1 needs a number" ;;
    *) return 1 ;;
  esac
  case "$1" in
    --shards) shards=$2 ;;
    --cpus-per-task) cpus=$2 ;;
    --max-running) max_running=$2 ;;
  esac
}

# check_array_options: the array options are whole numbers; sets `array` (0-<N-1>[%K])
check_array_options() {
  [ -n "$shards" ] || die "the number of shards is not set: pass --shards N (or set SHARDS)"
  is_count "$shards" || die "--shards $shards is not a positive integer"
  is_count "$cpus" || die "--cpus-per-task $cpus is not a positive integer"
  [ -z "$max_running" ] || is_count "$max_running" ||
    die "--max-running $max_running is not a positive integer"
  array=0-$((shards - 1))${max_running:+%$max_running}
}
