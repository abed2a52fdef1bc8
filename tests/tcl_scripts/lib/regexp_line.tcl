proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

set s "one\ntwo\nthree"
t regexp -inline {^t\w+} $s
t regexp -line -inline {^t\w+} $s
t regexp -all -line -inline {^\w+$} $s
t regexp -lineanchor -inline {^two$} $s
t regexp -linestop -inline {o.*} $s
t regexp -inline {o.*} $s
t regexp -linestop -inline {[^x]+} $s
t regexp -line -inline {e$} $s
t regexp -inline {e$} $s
t regexp -inline {(?n)^th} $s
t regexp -inline {(?p)o.*} $s
t regexp -inline {(?w)^two} $s
