proc p {} {
    error "long" 
}
catch {p ; set x [string repeat abcdefghij 20]; error "this command is long enough that its text should be truncated by the errorInfo logic in tcl because it exceeds one hundred and fifty bytes"}
puts $::errorInfo
