proc t {args} { if {[catch {uplevel 1 $args} r]} {set r "ERR $r"}; puts "[list $args] -> <$r>" }
t file nativename a//e./
t file nativename ///e.///./
t file nativename //
t file join //// /~/b.c//
t file join {x ye.~x/.d/} e.e.//.d/~x/
t file join {x y/~xa} {x y////}
t file join ./~/b.c
t file join a ./~x
t file join ~x/
t file rootname ///.d/..//
t file rootname b.c/
t file rootname a//f.g.h//~x/f.g.h/
t file extension f.g.h//
t file extension ./.d/////
t file extension e.//./////
t file dirname e./~/~x/~x
t file dirname a//b//
t file tail e./~x//////
t file tail a////~~x/
t file tail {//~x y}
t file split a/~b/c
t file split /~b
t file split ~/a
t file split //a//b//
t file dirname ~nosuchuser_zz/x
t file tail ~nosuchuser_zz
t file dirname ~nosuchuser_zz
t file nativename ~nosuchuser_zz/x
