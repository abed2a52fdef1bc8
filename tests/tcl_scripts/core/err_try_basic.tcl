puts [try {set x 1}]
puts [try {error oops} on error {m} {set m "caught $m"}]
puts [try {error oops} on error {m o} {dict get $o -code}]
try {puts body} finally {puts finally}
puts [try {return 5} on return {v} {set v "ret $v"}]
puts [try {break} on break {} {set r brk}]
puts [try {continue} on continue {} {set r cont}]
puts [try {set a 1} on ok {v} {set v "ok $v"}]
try { error x } on error {} { puts "handled" } finally { puts "fin" }
