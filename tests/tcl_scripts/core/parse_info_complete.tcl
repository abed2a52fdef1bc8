foreach s [list "set a 1" "set a \{" "puts \"abc" "puts \[foo" "set a {b}" "\}" "# \{" "puts \\" "set a(b" "set x \$\{a"] {
    puts [info complete $s]
}
