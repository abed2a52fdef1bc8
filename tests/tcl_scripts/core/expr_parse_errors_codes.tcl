# expr syntax errors: tclsh messages, TCL PARSE EXPR error codes, excerpts (issue 16)
foreach e {{08 + 1} {08} {0x} {1eq 1} {1.5e} {0b12} {0o9} {1.5x} {inf} {nan} {infinity+1} {Inf + luence + ()} {1e500} {3 + -08} {"08" + 1} {$x + 1} {1 # c}  {2**-1} {0x1g} {1_000} {a} {1 +} {08.5} {0.8e} {0.} {.5} {1e5x} {1.e3} {00} {09.} {1 eq1} {"a"eq"a"} {4 in {1 4}} {1in{1}} {0e} {- 1} {!1.5} {(1} {1)} {f(} {sin(1,)} {sin(,1)} {=} {1 = 2} {$} {$(} {[} {"} {\{} {1 ? 2} {1 : 2} {1 ? 2 : 3 : 4} {abs()} {nosuch(1)} {0x80000000000000000} {- - 1} {true && yes} {tru} {1 2} {-} {()} {int(1.5} {1 ,2} }  {
  set x 08
  puts "[list $e] -> [catch {expr $e} m] [list $m] $::errorCode"
}
foreach e {{0d12} {_a} {::tcl::mathfunc::abs(-1)} {tcl::mathfunc::abs(-1)} {abs (-1)} {1e+} {nan} {NaN(1)} {"nan"} {$y} {1?nan:2} {0o17 + 017} {1e5x} {infx} {inf} {-inf} {infinity} {in} {1 in1} {1 ini 2} {abc::} {a::b} {1 = = 2}} {
  set y nan
  puts "[list $e] -> [catch {expr $e} m] [list $m] $::errorCode"
}
# long expressions: the excerpt is 25 bytes around the error
foreach e [list "[string repeat 1234567890 5]*\"abc" "[string repeat x 30]" "(1+[string repeat \u00e9 30]" "1 + [string repeat 2 40] @ 3" "[string repeat {1 + } 20] )" "\$a(\[[string repeat y 40]"] {
  puts "[catch {expr $e} m] [list $m] $::errorCode"
  puts [string range $::errorInfo [string first "\n" $::errorInfo] end]
}
