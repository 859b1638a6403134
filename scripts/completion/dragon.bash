# bash completion for dragon and dragon-verify (installed as both names)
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
        -o|--case|--certificate|--certificates) COMPREPLY=($(compgen -f -- "$cur")); return ;;
        --path) COMPREPLY=($(compgen -W "spiral uturn" -- "$cur")); return ;;
        --format) COMPREPLY=($(compgen -W "csv json" -- "$cur")); return ;;
        --x) COMPREPLY=($(compgen -W "time radius" -- "$cur")); return ;;
        margin|speed) ;;
    esac
    local o
    case $cmd in
        trace) o="--path --from --to --step --format -o --radius --ratio" ;;
        collide) o="--from --to --tol --json" ;;
        pitch) o="--radius --range --scan --tol --json" ;;
        uturn) o="--radius --ratio --json" ;;
        maxspeed) o="--limit --from --to --step --json --radius --ratio" ;;
        draw) o="--time -o --path --zoom --no-inset --size --certificate --radius --ratio" ;;
        plot) if [ "$COMP_CWORD" -eq 2 ]; then COMPREPLY=($(compgen -W "margin speed" -- "$cur")); return; fi
              o="--from --to --samples --x --time --peak --path -o --radius --ratio" ;;
        animate) o="--from --to --fps --speedup -o --path --radius --ratio" ;;
        view) o="-o --path --from --to --fps --certificates --radius --ratio" ;;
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
        --certificates) COMPREPLY=($(compgen -d -- "$cur")); return ;;
        --budget|--max-prec|--time|--tolerance) return ;;
        --report|--out) COMPREPLY=($(compgen -d -- "$cur")); return ;;
        --kinds) COMPREPLY=($(compgen -W "state collision_at first_collision min_pitch uturn_state max_head_speed" -- "$cur")); return ;;
        --audit|--seed|--pitch|--speed|--benches|--start-turn|--radius|--ratio) return ;;
    esac
    if [[ $cur == -* ]]; then
        COMPREPLY=($(compgen -W "--json --jsonl --tighten --certificates --budget --max-prec --progress --no-progress --workbook --time --tolerance --report --pitch --speed --benches --start-turn --radius --ratio --audit --seed --kinds --out --help --version" -- "$cur"))
    else
        COMPREPLY=($(compgen -f -X '!*.@(json|xlsx)' -- "$cur") $(compgen -d -- "$cur"))
    fi
}
complete -F _dragon dragon
complete -F _dragon_verify dragon-verify
