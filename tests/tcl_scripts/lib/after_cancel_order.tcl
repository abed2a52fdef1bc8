# after cancel SCRIPT cancels the newest event with that script, a script before an id; after info lists newest first (issue 18)
set a [after idle {puts never}]
set b [after 10000 {puts never}]
set c [after idle {puts other}]
puts [after info]
after cancel {puts never}
puts [after info]
after cancel puts never
puts [after info]
after cancel $c
puts [after info]
set d [after idle [list after#99]]
after cancel after#99
puts [after info]
foreach id [after info] {after cancel $id}
