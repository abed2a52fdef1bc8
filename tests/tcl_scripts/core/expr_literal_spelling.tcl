# A number literal keeps its spelling for the string operators (expr-8.17);
# ::tcl::mathfunc::abs gives back a value that is not negative unchanged
# (expr-38.11, 38.13); round() of the double just below 0.5 (expr-46.9)
puts [list [expr 01eq1] [expr {01 eq 1}] [expr {0x10 eq 16}] [expr {1.0 eq 1}] [expr {1e0 eq "1e0"}] [expr {01 ne 1}] [expr {"01" eq 1}] [expr {01 == 1}]]
puts [list [expr {01}] [expr {0x10}] [expr {1e0}] [expr {01 in {01}}] [expr {01 in {1}}] [expr {0x1 ni {0x1}}] [expr {1 ? 01 : 2}] [expr {1 ? 0x10 eq "0x10" : 2}]]
puts [list [expr {(01) eq "01"}] [expr {-01 eq "-1"}] [expr {+01 eq "01"}] [expr {01 < 1}] [expr {01 eq 1.0}] [expr {01 eq [set x 01]}] [expr {1.50 eq "1.50"}] [expr {1.50 eq "1.5"}]]
puts [list [expr {0b11 eq "0b11"}] [expr {0o7 eq "0o7"}] [expr {true eq "true"}] [expr {Inf eq "Inf"}] [expr {inf eq "Inf"}] [expr {NaN eq "NaN"}] [expr {1e500 eq "1e500"}]]
puts [list [expr {inf ** 1}] [expr {1e0 ** 1}] [expr {inf eq "inf"}] [expr {nan eq "nan"}] [expr {infinity ne "Inf"}] [expr {0x10 ** 1}] [expr {01 ** 1}]]
proc p {} { expr {01 eq "01"} }
puts [p]
set s " 0x10"
puts [list [expr {abs($s)}] [expr {abs(" 0x10")}] [expr {abs(0x10)}] [expr {abs(-0x10)}]]
foreach v [list " \t0x0" 1e-324 -0x0 " -0" " +0" -0.0 0.0e5 -1e-400 -5 " 5 " 0b101 9223372036854775808 -9223372036854775808 1.50 -1.50 0 00] {
    puts "[list $v] -> [list [::tcl::mathfunc::abs $v]]"
}
foreach v {abc "" NaN {1 2}} {
    puts [list [catch {::tcl::mathfunc::abs $v} m] $m]
}
puts [list [catch {::tcl::mathfunc::abs} m] $m [catch {::tcl::mathfunc::abs 1 2} m] $m]
puts [list [expr {round(0.49999999999999994)}] [expr {round(-0.49999999999999994)}] [expr {round(2.5)}] [expr {round(-2.5)}] [expr {round(0.5)}] [expr {round(-0.5)}] [expr {round(1.4999999999999998)}]]
puts [list [expr {round(1e20+0.5)}] [expr {round(-1e20)}] [expr {round(4503599627370497.0)}] [expr {round(9223372036854775807.0)}] [expr {round(-9223372036854775808.0)}] [expr {round(1e300)}] [expr {round(-0.0)}]]
