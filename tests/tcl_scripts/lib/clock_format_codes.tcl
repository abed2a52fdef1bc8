set t 1234567890
foreach c {a A b B c C d D e g G h H I j J k l m M n N p P r R s S t T u U V w W x X y Y z Z %} {
    puts "%$c=[clock format $t -format %$c -gmt 1]"
}
puts [clock format $t -format "literal text %% and %Y" -gmt 1]
puts [clock format $t -format "" -gmt 1]
