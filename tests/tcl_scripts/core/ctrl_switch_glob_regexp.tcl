puts [switch -glob abc {a* {set r starts-a} default {set r other}}]
puts [switch -glob xyz {a* {set r a} *z {set r ends-z}}]
puts [switch -regexp abc123 {{^[a-z]+$} {set r letters} {[0-9]+} {set r digits}}]
puts [switch -nocase ABC {abc {set r nocase}}]
puts [switch -glob -nocase ABC {a?c {set r g}}]
switch -regexp -matchvar m -- foo123 {{([a-z]+)([0-9]+)} {puts $m}}
