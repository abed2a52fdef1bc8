set {a(b)} scalar
puts ${a(b)}
set {} empty
puts ${}
