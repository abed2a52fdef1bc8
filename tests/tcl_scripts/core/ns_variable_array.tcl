namespace eval n {
    variable arr
    array set arr {a 1 b 2}
    proc get {k} { variable arr; return $arr($k) }
}
puts [n::get b]
puts [lsort [array names n::arr]]
