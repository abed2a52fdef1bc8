foreach d {0 259200 1072915200 1104537600 1135987200 1230768000 1262217600 1293753600} {
    puts [clock format $d -format "%Y-%m-%d %a U%U W%W V%V G%G g%g j%j u%u w%w" -gmt 1]
}
