puts [list #\" a]
puts [list "\]{}" "a\"{b}" "\]{" "x{y}\]" "a\]\{"]
puts [list x #\"]
