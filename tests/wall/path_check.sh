#!/usr/bin/env bash
# Every repository path that a comment or a README names exists. Scans the comments of the
# sources (*.h, *.cc, *.cpp: // and /* */; *.sh, CMakeLists.txt, *.cmake, *.toml, *.py: #) and
# the whole text of every *.md, and prints each path that is not in the tree as FILE:LINE: PATH,
# then exits 1 if there is any.
#   path_check.sh ROOT          check the tree at ROOT
#   path_check.sh --self-test   check that stale paths planted in a scratch tree are found
#
# A path is a token that starts with a top-level folder (core/ recovery/ sim/ render/ tools/
# tests/ bench/ mjcf/ fuzz/ cmake/ .ci/) right after a space, a quote, a bracket or the line's
# start, and goes on with path characters. Accepted: a trailing `/`, globs (`mjcf/*.xml`; at
# least one file must match), brace alternatives (`recovery/failure_tree.{h,cc}`; each must
# exist), a component in capitals standing for a name (`fuzz/corpus/TARGET/`, `KIND.dot`), and
# trailing sentence punctuation. Not paths: a folder name inside a longer path
# (`build/tools/mend`, `build-san/fuzz/...`, `github.com/x/sim/y`), anything in a URL, and
# `#include` lines (the compiler checks those). A Markdown link, [text](target), must name a
# file or folder inside the clone (relative to the page; the #anchor is not checked). Scanned:
# the files git tracks or would track (ignored outputs such as build/ left out), or every file
# but build*/ and .git/ outside git; never fuzz/corpus/ (fuzz inputs).
set -euo pipefail

readonly kTopFolders='core|recovery|sim|render|tools|tests|bench|mjcf|fuzz|cmake|\.ci'

# Prints "FILE<TAB>LINE<TAB>PATH" for every path token in the comments of the sources and the
# text of the Markdown files named (relative to the working directory) on the command line.
path_tokens() {
  awk -v folders="$kTopFolders" '
    FNR == 1 { in_block = 0; kind = "hash"
               if (FILENAME ~ /\.(h|cc|cpp)$/) kind = "cpp"
               else if (FILENAME ~ /\.md$/) kind = "md" }
    /^[ \t]*#[ \t]*include[ \t]*[<"]/ { next }
    kind == "hash" && FNR == 1 && /^#!/ { next }
    { text = ""
      if (kind == "md") text = $0
      else if (kind == "hash") {
        if (match($0, /(^|[ \t])#/)) text = substr($0, RSTART + RLENGTH)
      } else text = cpp_comment($0)
      if (text == "") next
      if (kind == "md") {                                   # Markdown links: [text](target)
        rest = text
        while (match(rest, /\]\([^)[:space:]]+\)/)) {
          target = substr(rest, RSTART + 2, RLENGTH - 3)
          rest = substr(rest, RSTART + RLENGTH)
          if (target !~ /^(#|[A-Za-z][A-Za-z0-9+.-]*:)/) print FILENAME "\t" FNR "\tlink:" target
        }
      }
      gsub(/[A-Za-z][A-Za-z0-9+.-]*:\/\/[^ \t)>`"]*/, " ", text)           # URLs
      text = " " text
      while (match(text, token_re)) {
        token = substr(text, RSTART + 1, RLENGTH - 1)
        sub(/[.,:;]+$/, "", token)
        print FILENAME "\t" FNR "\t" token
        text = substr(text, RSTART + RLENGTH)
      }
    }
    function cpp_comment(rest,    out, k, from, line_at, block_at, end) {
      out = ""
      while (rest != "") {
        if (in_block) {
          end = index(rest, "*/")
          if (end == 0) { out = out " " rest; rest = "" }
          else { out = out " " substr(rest, 1, end - 1); rest = substr(rest, end + 2); in_block = 0 }
          continue
        }
        line_at = 0; from = 1
        while ((k = index(substr(rest, from), "//")) > 0) {   # a // not after ":" (URLs)
          k += from - 1
          if (k == 1 || substr(rest, k - 1, 1) != ":") { line_at = k; break }
          from = k + 2
        }
        block_at = index(rest, "/*")
        if (block_at > 0 && (line_at == 0 || block_at < line_at)) {
          rest = substr(rest, block_at + 2); in_block = 1
        } else {
          if (line_at > 0) out = out " " substr(rest, line_at + 2)
          rest = ""
        }
      }
      return out
    }
    BEGIN { token_re = "[][ \t`\"'"'"'(<{|=,;:*](" folders ")/([A-Za-z0-9_.*?+-]|/|\\{[A-Za-z0-9_.,*/+-]*\\})*" }
  ' "$@"
}

# True when the path token $2 exists under the root $1. Braces give alternatives that must all
# exist; a glob must match; a component in capitals alone (TARGET, KIND) is a placeholder.
path_exists() {
  local root=$1 token=$2 word
  local -a words
  if [[ $token =~ (^|/)[A-Z][A-Z_]+(/|\.|$) ]]; then   # TARGET/, KIND.dot: placeholders
    local part out="" parts
    IFS=/ read -ra parts <<< "$token"
    for part in "${parts[@]}"; do
      [[ $part =~ ^[A-Z][A-Z_]+(\..*)?$ && ${part%%.*} != README ]] && part="*${BASH_REMATCH[1]}"
      out+=${out:+/}$part
    done
    [[ $token == */ ]] && out+=/
    token=$out
  fi
  if [[ $token == *'{'*'}'* ]]; then
    set -f
    eval "words=( $token )"   # brace expansion only: the token holds path characters alone
    set +f
  else
    words=("$token")
  fi
  for word in "${words[@]}"; do
    if [[ $word == *[*?]* ]]; then
      compgen -G "$root/$word" > /dev/null || return 1
    else
      [[ -e $root/$word ]] || return 1
    fi
  done
}

# True when the Markdown link $3 of the file $2 (relative to the root $1) names a file or folder
# inside the root: a link out of the clone (../shared/...) is as broken as a missing file.
link_exists() {
  local top=$1 file=$2 target=${3%%#*} resolved
  [[ -n $target ]] || return 0
  [[ $target == /* ]] && return 1
  resolved=$(realpath -m "$top/$(dirname "$file")/$target")
  [[ $resolved == "$top" || $resolved == "$top"/* ]] && [[ -e $resolved ]]
}

# Prints, NUL-separated, the sources and docs under $1: the files git tracks or would track
# (ignored outputs left out) when $1 is a git work tree's top, else every file but build*/ and
# .git/. fuzz/corpus/ (fuzz inputs) is never scanned.
list_files() {
  local root=$1
  if [[ $(git -C "$root" rev-parse --show-toplevel 2> /dev/null) == "$(cd "$root" && pwd -P)" ]]
  then
    git -C "$root" ls-files -z -co --exclude-standard
  else
    (cd "$root" && find . \( -path './build*' -o -path ./.git \) -prune -o -type f -print0 |
       sed -z 's#^\./##')
  fi | grep -zE '(\.(h|cc|cpp|sh|cmake|toml|py|md)|(^|/)CMakeLists\.txt)$' |
    grep -zvE '^fuzz/corpus/' | sort -z
}

# Prints FILE:LINE: PATH for every path named in $root's comments and docs that does not exist.
stale_paths() {
  local root=$1 file line token
  local -a files
  local -A known=()
  mapfile -d '' files < <(list_files "$root")
  ((${#files[@]})) || return 0
  local top
  top=$(cd "$root" && pwd -P)
  while IFS=$'\t' read -r file line token; do
    if [[ $token == link:* ]]; then
      link_exists "$top" "$file" "${token#link:}" || echo "$file:$line: ${token#link:}"
      continue
    fi
    if [[ -z ${known[$token]+set} ]]; then
      if path_exists "$root" "$token"; then known[$token]=1; else known[$token]=0; fi
    fi
    [[ ${known[$token]} == 1 ]] || echo "$file:$line: $token"
  done < <(cd "$root" && path_tokens "${files[@]}")
}

check() {
  local root=${1%/}
  [[ -d $root ]] || { echo "path_check: $root: not a directory" >&2; return 2; }
  local found
  found=$(stale_paths "$root")
  if [[ -n $found ]]; then
    echo "$found"
    echo "path_check: $(wc -l <<< "$found") paths named in comments and docs do not exist" >&2
    return 1
  fi
  echo "path_check: every path named in a comment or a README exists"
}

self_test() {
  local scratch
  scratch=$(mktemp -d)
  trap 'rm -rf "$scratch"' RETURN
  mkdir -p "$scratch"/{core/kb,recovery,sim/truth,tools/campaign/report,tests/wall,mjcf,.ci}
  touch "$scratch"/core/kb/sexpr.{h,cc} "$scratch"/recovery/failure_tree.{h,cc} \
        "$scratch"/mjcf/pickup.xml "$scratch"/sim/truth/labeller.h "$scratch"/.ci/run
  cat > "$scratch/core/kb/ok.cc" << 'EOF'
#include "core/kb/missing_but_included.h"
// Reads core/kb/sexpr.h (see recovery/failure_tree.{h,cc} and mjcf/*.xml, sim/truth/).
/* A block naming `core/kb/sexpr.cc`,
   and sim/truth/labeller.h. */
const char* kData = "core/kb/not_a_comment.kb";  // https://github.com/a/b/sim/x.h
// Outputs are not checked: build/tools/mend, build-san/fuzz/x, $OUT/tools/y; sim/truth/NAME.h
// is a placeholder.
EOF
  cat > "$scratch/README.md" << 'EOF'
`.ci/run`, core/, [the tree](recovery/failure_tree.h), [a part](#x), [up](sim/truth/../../core/kb/).
See tools/campaign/report/ and [the web](https://example.org/a).
Run `build/tests/wall/x` or open https://example.org/core/none.h.
EOF
  printf '#!/usr/bin/env bash\n# runs .ci/run\necho "tools/none.sh"\n' > "$scratch/tests/wall/a.sh"
  check "$scratch" > /dev/null || { echo "self-test: a clean tree was refused" >&2; return 1; }
  local planted h='#'   # a '#' spelled out here would make these lines comments of this file
  for planted in 'core/kb/a.cc:// see sim/outcome_labeller.h' \
                 'core/kb/b.h:int x; /* from tools/data_dir.h */' \
                 'recovery/c.cc:  // recovery/failure_tree.{h,zz}' \
                 "tests/wall/d.sh:echo hi  $h tests/wall/gone.sh" \
                 "tests/wall/CMakeLists.txt:$h bench/nothing/" \
                 "sim/e.cmake:$h mjcf/*.urdf" \
                 "mjcf/f.toml:seed = 1  $h bench/campaigns/none.toml" \
                 "tools/g.py:$h tools/campaign/statistics.h" \
                 'tools/h.md:The trials (`tools/campaign/trial_record.h`).' \
                 'tools/i.md:See [the design](../../shared/docs/design.md).' \
                 'tools/j.md:See [the tree](../recovery/gone.h#top).'; do
    local file=${planted%%:*} line=${planted#*:}
    echo "$line" > "$scratch/$file"
    if check "$scratch" 2> /dev/null > /dev/null; then
      echo "self-test: the stale path in '$line' ($file) was not found" >&2
      return 1
    fi
    rm "$scratch/$file"
  done
  echo "path_check: self-test passed (11 planted stale paths found, a clean tree accepted)"
}

if [[ ${1:-} == --self-test ]]; then self_test; else check "${1:?usage: path_check.sh ROOT}"; fi
