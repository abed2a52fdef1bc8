proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }

t regexp -inline {\x41\x42} AB
t regexp -inline {\u0041} A
t regexp -inline {\101} A
t regexp -inline {\t} "a\tb"
t regexp -inline {\n} "a\nb"
t regexp -inline {\e} "\x1b"
t regexp -inline {\cA} "\x01"
t regexp -inline {\b} "\b"
t regexp -inline {\B} "\\"
t regexp -inline {\.\*\+\?} "a.*+?"
t regexp -inline {\[\]\(\)\{\}} {[](){}}
t regexp -inline {\$\^\|} {$^|}
t regexp -inline {[\]a]+} "]a]"
t regexp -inline {[a\-z]+} "a-z"
t regexp -inline {[\n\t]+} "x\n\ty"
