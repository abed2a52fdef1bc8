set d {a 1 b 2}
dict with d {
    set a 10
    error "inside with"
}
