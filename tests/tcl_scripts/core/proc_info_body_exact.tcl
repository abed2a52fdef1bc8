proc p {a} {
    # keep this comment
    return [list $a   "spaced"]
}
puts "<[info body p]>"
