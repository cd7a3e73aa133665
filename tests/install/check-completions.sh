#!/bin/bash
# The bash completion offers what --help lists: every command at every depth,
# every option of each, and the choice values of each {a,b,c} option, read
# from the help text of the binary (not from a list kept here); the man page
# has a section for every command that lists each of its options.
#
#   check-completions.sh SPLICE COMPLETION_FILE MAN_PAGE
set -u
splice=$1 man=$3
# shellcheck source=/dev/null
source "$2" || { echo "cannot source $2" >&2; exit 1; }
status=0
complete_words() {  # the completions of the words given, the last one being completed
    COMP_WORDS=("$@")
    COMP_CWORD=$((${#COMP_WORDS[@]} - 1))
    COMPREPLY=()
    _splice
    printf '%s\n' "${COMPREPLY[@]}"
}
missing() { echo "$1: $2" >&2; status=1; }

check() {  # check WORD... : the command path
    local help cmd opts line names choices sub
    help=$("$splice" "${@:2}" --help) || { echo "$* --help failed" >&2; status=1; return; }
    opts=$(complete_words "$@" -)
    # The command's man section: from its .SS line to the next one.
    local section
    if [ $# -gt 1 ]; then
        section=$(awk -v head=".SS \"$*\"" '$0 == head { on = 1; next } /^\.S[SH] / { on = 0 } on' "$man")
        [ -n "$section" ] || missing "$*" "the man page has no section .SS \"$*\""
    else
        section=$(awk '/^\.SH OPTIONS/ { on = 1; next } /^\.SH / { on = 0 } on' "$man")
    fi
    # Option lines: "  -o,--output TEXT   description" (two spaces, then a dash).
    while IFS= read -r line; do
        names=${line#  }
        names=${names%% *}
        for n in ${names//,/ }; do
            grep -qxF -- "$n" <<<"$opts" || missing "$*" "the completion lacks $n"
            # In roff \fB\-\-name\fR; a help flag like the top level's is listed once, under OPTIONS.
            [[ $names == -h,--help ]] && [ $# -gt 1 ] && continue
            grep -qF -- "\\fB${n//-/\\-}\\fR" <<<"$section" || missing "$*" "the man page lacks $n"
        done
        if [[ $line =~ \{([^}]*)\} ]]; then
            choices=$(complete_words "$@" "${names##*,}" "")
            for c in ${BASH_REMATCH[1]//,/ }; do
                grep -qxF -- "${c%%->*}" <<<"$choices" || missing "$* ${names##*,}" "the completion lacks the value ${c%%->*}"
            done
        fi
    done < <(grep -E '^  -' <<<"$help")
    # Subcommand lines: "  name   description", under "Subcommands:".
    for sub in $(sed -n '/^Subcommands:/,$p' <<<"$help" | grep -E '^  [a-z][a-z0-9-]*  ' | awk '{print $1}'); do
        grep -qxF "$sub" <<<"$(complete_words "$@" "")" || missing "$*" "the completion lacks the command $sub"
        check "$@" "$sub"
    done
}
check splice
[ "$status" -eq 0 ] && echo "completions and man page: every command, option and choice of --help is there"
exit "$status"
