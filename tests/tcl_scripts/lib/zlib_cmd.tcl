# zlib: checksums, the three formats and their bytes, gzip headers, errors, zlib stream
# (tclsh 8.6 is the truth; its quirks -- the wrong list in a bad header type's message,
# a stream header before it is complete -- are left out)
set d "hello hello hello world \u00e9"
puts [binary encode hex [zlib compress $d]]
puts [binary encode hex [zlib deflate $d 9]]
puts [binary encode hex [zlib gzip $d]]
puts [binary encode hex [zlib gzip $d -header {filename a.txt time 5 comment hi os 3}]]
puts [zlib gunzip [zlib gzip $d -header {filename a.txt time 5 comment hi}] -headerVar h]
puts $h
zlib gunzip [zlib gzip $d] -headerVar h; puts $h
puts [zlib crc32 $d]; puts [zlib adler32 $d]; puts [zlib crc32 abc 5]; puts [zlib adler32 ""]
puts [zlib crc32 "\u20ac"]
puts [string length [zlib compress "\u20ac"]]
foreach c {{zlib} {zlib foo} {zlib compress} {zlib compress a 10} {zlib gzip a -level 11} {zlib gzip a 11} {zlib gzip a -foo 1} {zlib decompress xyz} {zlib inflate xyz} {zlib gunzip xyz} {zlib decompress [zlib compress abc] 5} {zlib inflate [zlib deflate abc] 100} {zlib crc32 a b} {zlib gzip a -header {foo 1}} {zlib gzip a -header {os x}} {zlib decompress [string range [zlib compress abcdef] 0 end-3]} {zlib gunzip [zlib gzip abc] -buffersize 10}} {
  puts "[catch $c e] $e | $::errorCode"
}
foreach h {{} {os 5} {time 7} {type text} {crc 1} {filename ab comment cd crc 1} {filename "\u00e9\u20ac"} {crc x} {time x}} {
  if {[catch {puts "$h: [binary encode hex [zlib gzip abc -header $h]]"} e]} {puts "$h: err $e $::errorCode"}
}
foreach l {0 1 2 9} { puts "$l: [binary encode hex [zlib gzip abc -level $l]] [binary encode hex [zlib gzip abc -level $l -header {}]] [binary encode hex [zlib deflate abcabcabcabc $l]]"}
foreach h {{} {os 5} {time 7} {type text} {crc 1} {filename ab comment cd crc 1}} {
  zlib gunzip [zlib gzip abc -header $h] -headerVar v; puts $v
}
puts [catch {zlib decompress "[zlib compress abc]xyz"} e]$e
puts [catch {zlib gunzip "[zlib gzip abc]xyz"} e]$e
puts [catch {zlib inflate "[zlib deflate abc]xyz"} e]$e
puts [catch {zlib gunzip [zlib compress abc]} e]$e
puts [catch {zlib gunzip ""} e]$e
puts [catch {zlib decompress ""} e]$e
puts [catch {zlib inflate ""} e]$e
puts [catch {zlib gzip abc -level} e]$e
puts [catch {zlib gunzip abc -headerVar} e]$e
puts [catch {zlib adler32 abc 4294967295} e]$e
puts [catch {zlib adler32 abc -1} e]$e
puts [string length [zlib compress [string repeat abcdefghij 10000]]]
puts [binary encode hex [zlib deflate ""]]
puts [zlib comp abc]
set s [zlib stream deflate]
puts $s
puts [info commands ::tcl::zlib*]
$s put abc
$s put -flush def
puts [binary encode hex [$s get]]
$s put -finalize ghi
puts [binary encode hex [$s get]]
puts [$s eof]
puts [$s checksum]
puts [catch {$s foo} e]$e
$s close
set s [zlib stream inflate]
$s put [zlib deflate abcdefgh]
puts [$s get 3]/[$s get]/[$s eof]
$s reset
$s put [zlib deflate xyz]
puts [$s get]
$s close
set s [zlib stream gunzip]
$s put [zlib gzip abc -header {filename f}]
puts [$s get]
puts [$s header]
$s close
set s [zlib stream compress -level 9]
$s add -finalize abc
puts [catch {$s add abc} e]$e
puts [string length [$s get]]
puts [catch {zlib stream foo} e]$e
puts [catch {zlib stream inflate -level 3} e]$e
puts [catch {zlib stream deflate -level 33} e]$e
puts [catch {zlib stream} e]$e
set s [zlib stream gzip -header {filename x}]
puts [binary encode hex [$s add -finalize abc]]
$s close
set s [zlib stream decompress]
puts [catch {$s put xyz; $s get} e]$e
rename $s {}
puts [info commands ::tcl::zlib*]
set s [zlib stream compress -level 9]
puts [binary encode hex [$s add -finalize abc]]
puts [catch {$s add abc} e]$e
puts [$s checksum]
puts [catch {zlib stream foo} e]$e
puts [catch {zlib stream inflate -level 3} e]$e
puts [catch {zlib stream deflate -level 33} e]$e
puts [catch {zlib stream} e]$e
puts [catch {zlib stream deflate -foo 1} e]$e
puts [catch {zlib stream deflate -level} e]$e
set s [zlib stream gzip -header {filename x}]
puts [binary encode hex [$s add -finalize abc]]
puts [$s checksum]
puts [catch {$s header} e]$e
$s close
set s [zlib stream decompress]
puts [catch {$s put xyz; $s get} e]$e
puts [$s checksum]
rename $s {}
set s [zlib stream decompress]
puts [$s checksum]
$s put [zlib compress hello]
puts [$s get 2]
puts [$s checksum]:[$s eof]
puts [$s get]:[$s checksum]:[$s eof]
puts [catch {$s put more} e]$e
puts [catch {$s get} e]$e
puts [catch {$s put -foo x} e]$e
puts [catch {$s get x} e]$e
puts [catch {$s get 1 2} e]$e
puts [catch {$s close x} e]$e
puts [catch {$s eof x} e]$e
puts [catch {$s header} e]$e
$s close
set s [zlib stream inflate]
puts [$s checksum]
$s put [zlib deflate hi]; puts [$s get]:[$s checksum]
set s [zlib stream deflate]
puts [$s checksum]
puts [binary encode hex [$s add -fullflush a]]
puts [binary encode hex [$s add b]]
puts [binary encode hex [$s flush]][binary encode hex [$s get]]
puts [binary encode hex [$s finalize]][binary encode hex [$s get]]
puts [catch {$s add -flush -finalize x} e]$e
set s [zlib stream gzip]
puts [binary encode hex [$s add -finalize abc]]
puts [catch {zlib stream gunzip -header {}} e]$e
puts [catch {zlib stream compress -header {}} e]$e
puts [llength [info commands ::tcl::zlib::*]]
# round trips of larger and random data, every level
expr {srand(7)}
set big ""
for {set i 0} {$i < 3000} {incr i} { append big [format %c [expr {int(rand() * 256)}]] [string repeat x [expr {$i % 7}]] }
foreach l {0 1 5 9} {
    set c [zlib compress $big $l]
    puts "$l [string length $c] [zlib crc32 $c] [string equal [zlib decompress $c] $big]"
    puts "$l [zlib crc32 [zlib deflate $big $l]] [zlib crc32 [zlib gzip $big -level $l]]"
    puts [string equal [zlib gunzip [zlib gzip $big -level $l -header {filename big.bin time 99}]] $big]
}
set s [zlib stream compress]
for {set i 0} {$i < [string length $big]} {incr i 700} { append out [$s add [string range $big $i $i+699]] }
append out [$s add -finalize ""]
puts [list [zlib crc32 $out] [string equal [zlib decompress $out] $big] [$s checksum] [zlib adler32 $big]]
$s close
set s [zlib stream decompress]
set back ""
for {set i 0} {$i < [string length $out]} {incr i 100} { append back [$s add [string range $out $i $i+99]] }
puts [list [string equal $back $big] [$s eof] [$s checksum]]
$s close
set s [zlib stream deflate -dictionary abcdefgh]
set d [$s add -finalize abcdefghabcdefgh]
puts [binary encode hex $d]
$s close
