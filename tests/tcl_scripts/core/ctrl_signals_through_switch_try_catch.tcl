set x 10
set r [catch {
  proc p {n} {
    set total 0
    foreach v [list 1 2 $n] {
      incr total $v
    }
    return $total
  }
  p 5
} res]
puts "$r $res"
proc q {} {
    set i 0
    while {1} {
        incr i
        switch -- $i {
            1 { continue }
            3 { break }
        }
        puts "i=$i"
    }
    return $i
}
puts [q]
proc w {} {
  for {set i 0} {$i < 3} {incr i} {
    try {
      if {$i == 1} { continue }
      puts "try $i"
    } finally {
      puts "fin $i"
    }
  }
}
w
proc z {} {
  foreach x {a b c} {
    catch {
      if {$x eq "b"} { break }
    }
    puts "z $x"
  }
}
z
