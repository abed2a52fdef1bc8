proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

t exec printf "%s\n" c b a | sort
t exec printf "x\ny\n" | wc -l
t exec echo hello | tr h H | tr o 0
t exec sh -c "echo a 1>&2" 2>@1
t exec sh -c "echo out; echo err 1>&2" 2>@1
t exec sh -c "exit 0"
t exec true
t exec false
t exec sh -c {echo "quoted  spaces"}
