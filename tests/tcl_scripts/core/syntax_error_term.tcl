# the text errorInfo shows for a syntax error ends at Tcl's parse term: ${ of a missing close-brace, the ( of a missing ) (misc-1.2)
foreach s [list "set x \$a(b" "set x \${ab" "set x \$a(\[b \${c)" "set x \[a \${b" "set x \"a \${b" "set x {a" "set x \[a" "set x \"ab" "set x {a}b" "set x \"a\"b" "set x \$a(\[b \$\{zz)\n# comment\n# comment2\n"] {
  catch {eval $s}; puts [string map {\n |} $::errorInfo]
  proc p {} $s
  catch p; puts [string map {\n |} $::errorInfo]
}
