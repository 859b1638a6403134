# bash completion for dragon and dragon-verify (installed under both names).
# Every option of every subcommand (tests/install_test.sh checks them against --help);
# folders where a folder is asked for, files where a file is, the values of
# options that take a word from a list.
_dragon_model_opts="--pitch --speed --benches --start-turn --case --help"
_dragon()
{
    local cur prev cmd
    cur=${COMP_WORDS[COMP_CWORD]}
    prev=${COMP_WORDS[COMP_CWORD-1]}
    if [ "$COMP_CWORD" -eq 1 ]; then
        COMPREPLY=($(compgen -W "trace collide pitch uturn maxspeed draw plot animate view solve --help --version" -- "$cur"))
        return
    fi
    cmd=${COMP_WORDS[1]}
    case $prev in
        -o)
            case $cmd in
                solve|animate) COMPREPLY=($(compgen -d -- "$cur")) ;;  # a folder
                *) COMPREPLY=($(compgen -f -- "$cur")) ;;
            esac
            return ;;
        --case|--certificate) COMPREPLY=($(compgen -f -X '!*.json' -- "$cur") $(compgen -d -- "$cur")); return ;;
        --certificates) COMPREPLY=($(compgen -d -- "$cur")); return ;;
        --path) COMPREPLY=($(compgen -W "spiral uturn" -- "$cur")); return ;;
        --format)
            case $cmd in
                trace) COMPREPLY=($(compgen -W "csv json" -- "$cur")) ;;
                view) COMPREPLY=($(compgen -W "html" -- "$cur")) ;;
                *) COMPREPLY=($(compgen -W "png svg pdf" -- "$cur")) ;;
            esac
            return ;;
        --x) COMPREPLY=($(compgen -W "time radius" -- "$cur")); return ;;
        --pitch|--speed|--benches|--start-turn|--from|--to|--step|--tol|--radius|--ratio|--range|--scan|--limit|--time|--zoom|--size|--samples|--fps|--speedup)
            return ;;  # a number
    esac
    local o
    case $cmd in
        trace) o="--path --from --to --step --format -o --radius --ratio" ;;
        collide) o="--from --to --tol --json" ;;
        pitch) o="--radius --range --scan --tol --json" ;;
        uturn) o="--radius --ratio --json" ;;
        maxspeed) o="--limit --from --to --step --json --radius --ratio" ;;
        draw) o="--time -o --format --path --zoom --no-inset --size --certificate --radius --ratio" ;;
        plot) if [ "$COMP_CWORD" -eq 2 ]; then COMPREPLY=($(compgen -W "margin speed" -- "$cur")); return; fi
              o="--from --to --samples --x --time --peak --path -o --format --radius --ratio" ;;
        animate) o="--from --to --fps --speedup -o --path --radius --ratio" ;;
        view) o="-o --format --path --from --to --fps --certificates --radius --ratio" ;;
        solve) o="-o" ;;
    esac
    COMPREPLY=($(compgen -W "$o $_dragon_model_opts" -- "$cur"))
}
_dragon_verify()
{
    local cur prev
    cur=${COMP_WORDS[COMP_CWORD]}
    prev=${COMP_WORDS[COMP_CWORD-1]}
    case $prev in
        --certificates|--report|--out|-o|--resume|--atlas-merge) COMPREPLY=($(compgen -d -- "$cur")); return ;;  # folders (created when missing)
        --atlas) COMPREPLY=($(compgen -W "first_collision min_pitch max_head_speed uturn" -- "$cur")); return ;;
        --vary|--set) COMPREPLY=($(compgen -W "pitch= head_speed= start_turn= benches= head_length= body_length= tail_length= width= handle_inset= radius= ratio= limit=" -- "$cur")); compopt -o nospace 2>/dev/null; return ;;
        --case) COMPREPLY=($(compgen -f -X '!*.json' -- "$cur") $(compgen -d -- "$cur")); return ;;
        -j) return ;;
        --kinds) COMPREPLY=($(compgen -W "state collision_at first_collision min_pitch uturn_state max_head_speed" -- "$cur")); return ;;
        --paths) COMPREPLY=($(compgen -W "random" -- "$cur")); return ;;
        --max-wrong) COMPREPLY=($(compgen -W "all 20 100 1000" -- "$cur")); return ;;
        --budget|--max-prec|--time|--tolerance|--audit|--seed|--pitch|--speed|--benches|--start-turn|--radius|--ratio) return ;;
    esac
    if [[ $cur == -* ]]; then
        COMPREPLY=($(compgen -W "--json --jsonl --tighten --certificates --budget --max-prec --progress --no-progress --no-reuse --arb-only
                                 --workbook --time --tolerance --report --first --max-wrong --pitch --speed --benches --start-turn
                                 --radius --ratio --audit --seed --kinds --paths --out --atlas --vary --set --case -j -o --emit
                                 --resume --atlas-merge --help --version" -- "$cur"))
    else
        COMPREPLY=($(compgen -f -X '!*.@(json|xlsx)' -- "$cur") $(compgen -d -- "$cur"))
    fi
}
complete -F _dragon dragon
complete -F _dragon_verify dragon-verify
