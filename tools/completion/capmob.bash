# bash completion for capmob (installed as share/bash-completion/completions/capmob)
_capmob()
{
    local cur prev cmd
    cur=${COMP_WORDS[COMP_CWORD]}
    prev=${COMP_WORDS[COMP_CWORD-1]}
    cmd=${COMP_WORDS[1]}
    local commands="eval sweep run merge check stability planar-study verify terms peaks bench report version"
    local quantities="self pair ur utheta planar-self self-kernel self-step self-msd self-msd-exponent self-spectrum planar-kernel planar-step planar-msd planar-msd-exponent"
    local keys="b= h= C= alpha= beta= alphaB= EB= betaB= theta= phase= a= eta= kS= kB= omega= f= tau= model= t= T_K="
    local tol="--digits --rel-tol --abs-tol --engine --method --max-terms --help"
    if [ "$COMP_CWORD" -eq 1 ]; then
        COMPREPLY=($(compgen -W "$commands --help --version -V" -- "$cur"))
        return
    fi
    case $prev in
        --engine) COMPREPLY=($(compgen -W "arb mpfr double" -- "$cur")); return ;;
        --method) COMPREPLY=($(compgen -W "auto direct fraction" -- "$cur")); return ;;
        --format) COMPREPLY=($(compgen -W "text json junit" -- "$cur")); return ;;
        --match-inputs) COMPREPLY=($(compgen -W "exact double" -- "$cur")); return ;;
        --model) COMPREPLY=($(compgen -W "shear bending both all" -- "$cur")); return ;;
        --plot) COMPREPLY=($(compgen -f -- "$cur")); return ;;
        -o|--output) COMPREPLY=($(compgen -d -- "$cur")); return ;;
    esac
    case $cmd in
        eval|sweep)
            if [ "$COMP_CWORD" -eq 2 ]; then
                COMPREPLY=($(compgen -W "$quantities" -- "$cur"))
            else
                local extra=""
                [ "$cmd" = sweep ] && extra="--log --lin --list --timing --jobs --keep-going --quiet"
                COMPREPLY=($(compgen -W "$keys $tol $extra" -- "$cur"))
                compopt -o nospace 2>/dev/null
            fi ;;
        run) COMPREPLY=($(compgen -W "-o --output --jobs --shard --engine --timing --force --max-rows --progress --no-progress --quiet --help" -- "$cur"))
             [ "${cur#-}" = "$cur" ] && COMPREPLY+=($(compgen -f -X '!*.ini' -- "$cur")) ;;
        merge) COMPREPLY=($(compgen -W "-o --output --force --help" -- "$cur")); COMPREPLY+=($(compgen -d -- "$cur")) ;;
        check) COMPREPLY=($(compgen -W "--every --jobs --engine --method --help" -- "$cur")); COMPREPLY+=($(compgen -d -- "$cur")) ;;
        verify) COMPREPLY=($(compgen -W "--rel-tol --abs-tol --max-ulps --match-inputs --subset --declined-ok --declined-max --estimates --allow-uncertified --format -o --output --help" -- "$cur"))
                [ "${cur#-}" = "$cur" ] && COMPREPLY+=($(compgen -f -X '!*.csv' -- "$cur")) ;;
        planar-study) COMPREPLY=($(compgen -W "--b-min --digits --h-over-b --model --beta --betaB --time --plot --help" -- "$cur")) ;;
        report) COMPREPLY=($(compgen -W "--quick --plot --help" -- "$cur")) ;;
        bench) COMPREPLY=($(compgen -W "--quick --near-plane --points --seed --worst --help" -- "$cur")) ;;
        *) COMPREPLY=($(compgen -W "--help" -- "$cur")) ;;
    esac
}
complete -F _capmob capmob
