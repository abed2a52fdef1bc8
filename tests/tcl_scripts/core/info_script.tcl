puts [file tail [info script]]
