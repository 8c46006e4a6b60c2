#!/usr/bin/env bash
# Runs one libFuzzer target as the CTest label `fuzz` does: first every regression input
# (the seed corpus, and the large crashers made here rather than kept in the repository), then
# fuzzing for a bounded time. Any crash, leak, timeout or out-of-memory fails it (exit != 0).
#   run_fuzzer.sh FUZZER SEED_DIR WORK_DIR SECONDS
set -euo pipefail
fuzzer=$1 seed=$2 work=$3 seconds=$4
name=$(basename "$fuzzer")
mkdir -p "$work/corpus" "$work/big" "$work/artifacts"
limits=(-rss_limit_mb=2048 -timeout=10 -malloc_limit_mb=2048)

# repeat STRING N: STRING (no newline in it) written N times
# (yes in a process substitution: its SIGPIPE is not a failure under pipefail)
repeat() { head -c $((${#1} * $2)) < <(yes "$1" | tr -d '\n'); }

# the large regression inputs (oversized and deeply nested files), made at test time
case "$name" in
  kb_parser_fuzzer)
    { printf '(ACTION-TYPE X '; repeat '(' 50000; } > "$work/big/nested_50000.kb"
    repeat '(' 300000 > "$work/big/nested_top_300000.kb"
    { printf '(ACTION-TYPE '; repeat A 1048576; printf ' () EFFECTOR)\n'; } > "$work/big/symbol_1mb.kb"
    head -n 40000 < <(yes '(ACTION-TYPE A () EFFECTOR)') > "$work/big/duplicates.kb"
    ;;
  outcome_model_parser_fuzzer)
    { printf '(OUTCOME-MODEL M (ACTION A ()) '; repeat '(' 50000; } > "$work/big/nested_50000.kb"
    ;;
  plan_parser_fuzzer)
    for ((i = 0; i < 2000; ++i)); do printf 'P%d = BEGIN P%d END\n' "$i" $((i + 1)); done \
      > "$work/big/call_chain_2000.plan"
    ;;
  json_lines_fuzzer)
    { repeat '[' 100000; printf '\n'; } > "$work/big/nested_100000.jsonl"
    ;;
  campaign_config_fuzzer)
    { printf 'x = '; repeat '[' 100000; printf '\n'; } > "$work/big/nested_array.toml"
    { printf '[a'; repeat '.a' 200000; printf ']\nb = 1\n'; } > "$work/big/deep_table_header.toml"
    { printf 'a'; repeat '.a' 200000; printf ' = 1\n'; } > "$work/big/deep_dotted_key.toml"
    { printf 'x = '; repeat '{a=' 100000; printf '1'; repeat '}' 100000; printf '\n'; } \
      > "$work/big/nested_inline_tables.toml"
    for ((i = 0; i < 5000; ++i)); do printf '[t%d]\n' "$i"; done > "$work/big/many_tables.toml"
    ;;
esac

# 1. each regression input, whole (libFuzzer would cut corpus files to -max_len)
inputs=("$seed"/*)
big=("$work/big"/*)
[[ -e "${big[0]}" ]] && inputs+=("${big[@]}")
"$fuzzer" "${limits[@]}" -artifact_prefix="$work/artifacts/" "${inputs[@]}"

# 2. fuzzing from the seed corpus, new inputs kept in WORK_DIR (the repository is not written)
"$fuzzer" "${limits[@]}" -max_total_time="$seconds" -print_final_stats=1 -max_len=8192 \
  -artifact_prefix="$work/artifacts/" "$work/corpus" "$seed"
