# in the temporary directory, not the script's (tcl_diff runs scripts with the source tree as cwd)
close [file tempfile path rqs_io_encoding]
set s "caf\u00e9 \u4e2d"
foreach enc {utf-8 iso8859-1 ascii binary} {
    set f [open $path w]
    fconfigure $f -encoding $enc
    puts -nonewline $f $s
    close $f
    set size [file size $path]
    set f [open $path]
    fconfigure $f -encoding $enc
    set back [read $f]
    close $f
    puts "$enc $size [string length $back]"
}
file delete $path
