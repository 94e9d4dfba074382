# SPDX-License-Identifier: GPL-2.0-or-later
# fish completion for mathc-verify, installed as share/fish/vendor_completions.d/mathc-verify.fish. As the bash
# completion, it reads the commands, options and choices from the program's own --help pages.

# The command on the line so far; false when there is none yet.
function __mathc_verify_command
    for word in (commandline -opc)[2..-1]
        string match -q -- '-*' $word; or begin; echo $word; return 0; end
    end
    return 1
end

# The commands, from `mathc-verify --help`.
function __mathc_verify_commands
    set -l program (commandline -opc)[1]
    $program --help 2>/dev/null | sed -n '/^Subcommands:/,$p' | string match -r '^  [a-z]+' | string trim
end

# The options of the command on the line (of the program before one), from its --help page.
function __mathc_verify_options
    set -l program (commandline -opc)[1]
    $program (__mathc_verify_command) --help 2>/dev/null | string match -ar -- '--[a-z][a-z-]*' | sort -u
end

# The choices of the option before the cursor, `--format TEXT:{text,json,junit}`, or nothing.
function __mathc_verify_choices
    set -l words (commandline -opc)
    set -l option $words[-1]
    string match -q -- '--*' $option; or return
    set -l command (__mathc_verify_command)
    begin
        test -n "$command"; and $words[1] $command --help
        $words[1] --help
    end 2>/dev/null | string match -r -- "$option [A-Z]+:\{[^}]*\}" | head -n 1 |
        string replace -r '.*\{' '' | string replace '}' '' | string split ,
end

# True when the option before the cursor takes one of a list of choices.
function __mathc_verify_wants_choice
    test (count (__mathc_verify_choices)) -gt 0
end

# True when the word at the cursor starts an option.
function __mathc_verify_at_option
    string match -q -- '-*' (commandline -ct)
end

complete -c mathc-verify -f
complete -c mathc-verify -n __mathc_verify_wants_choice -a '(__mathc_verify_choices)'
complete -c mathc-verify -n 'not __mathc_verify_wants_choice; and __mathc_verify_at_option' -a '(__mathc_verify_options)'
complete -c mathc-verify -n 'not __mathc_verify_wants_choice; and not __mathc_verify_at_option; and not __mathc_verify_command >/dev/null' -a '(__mathc_verify_commands)'
complete -c mathc-verify -n 'not __mathc_verify_wants_choice; and not __mathc_verify_at_option; and __mathc_verify_command >/dev/null' -F
