# A syntax error compiled into a script: caught, its options are the ones
# compiled in (-code -level -errorcode -errorinfo -errorline), -errorstack after
# them, its INNER {syntax message options} (INST_SYNTAX)
proc p {} { catch {set x [list a \{]; eval $x} m o; return $o }
puts [p]
catch {eval "\{"} m o; puts $o
proc r {} { catch {eval "\{"} m o; return $o }
puts [r]
proc s {} { set b "set y 1\n  \{"; catch $b m o; return $o }
puts [s]
