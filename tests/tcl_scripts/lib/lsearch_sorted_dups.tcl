foreach l {{a b b c} {b b b} {a a b} {a b c c} {a a a a a b} {a b b b b b b c}} {
  foreach p {a b c 0 d} {
    puts "$l $p: [lsearch -sorted $l $p] [lsearch -sorted -inline $l $p] [lsearch -sorted -decreasing [lreverse $l] $p] [lsearch -bisect $l $p]"
  }
}
foreach l {{1 2 2 2 3} {1 1} {5 5 5 5 5 5 5 5} {1 2 3 3 3 3 3 3 3 4}} {
  foreach p {0 1 2 3 5 9} {
    puts "$l $p: [lsearch -sorted -integer $l $p] [lsearch -bisect -integer $l $p] [lsearch -sorted -integer -start 2 $l $p]"
  }
}
