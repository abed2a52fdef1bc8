foreach tz {:UTC UTC +0000 +0100 -0500 +0545} {
    puts "$tz [clock format 1700000000 -format {%Y-%m-%d %H:%M:%S %z} -timezone $tz]"
    puts "$tz [clock format 1690000000 -format {%H:%M %z} -timezone $tz]"
}
