proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

set old [pwd]
set d [file join $old tmp_pwd_dir]
file mkdir $d
cd $d
t file tail [pwd]
cd ..
t string equal [pwd] $old
t cd [file join $old no_such_dir]
t cd a b
t pwd x
cd $old
file delete $d
puts done
