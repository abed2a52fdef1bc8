namespace eval d { proc f {} { namespace delete ::d; return still-running } }
puts [d::f]
puts [namespace exists d]
