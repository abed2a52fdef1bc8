# Unique-prefix lookup of options and subcommands (Tcl_GetIndexFromObj,
# ensembles): messages and error codes.
proc try_it {script} {
    set r [catch $script m o]
    set code [expr {[dict exists $o -errorcode] ? [dict get $o -errorcode] : "-"}]
    puts "$script => $r {$m} {$code}"
}
foreach s {
    {array} {array foo x} {array s} {array n}
    {info foo} {info}
    {namespace zz}
    {string foo} {string} {dict foo} {file foo} {chan foo} {clock foo}
    {encoding foo} {encoding}
    {binary foo} {binary}
    {lsort -foo x} {lsort - x} {lsort -i x} {lsearch - x y}
    {array names a -foo x} {array names a - x} {array names a -ex x}
    {subst -foo x} {subst - x} {subst -no x} {subst -nob {a\n}}
    {switch -g x {x {set y 1}}} {switch - x {x {set y 1}}} {switch -foo x {x {}}}
    {try {} x y} {try {} o x} {try {} t x} {try {} f}
    {regexp - a b} {regexp -l a b} {regexp -n a b}
    {string match - a b} {string map - a b} {string compare - a b}
    {string compare -no a b} {string is foo x}
    {exec - x} {exec -i echo} {file delete - x} {file delete -f x}
    {fconfigure stdout - x} {fconfigure stdout -bu}
    {close stdin foo} {seek stdin 0 foo}
    {clock format 0 -foo x}
    {dict filter {} x y} {dict filter {} k}
} {
    try_it $s
}
proc in_proc {} {
    foreach s {{try {} x y} {try {} o x} {switch -g x {x {set y 1}}}} {
        try_it $s
    }
}
in_proc
