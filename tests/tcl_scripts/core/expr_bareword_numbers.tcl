foreach e {3x 1.5e 0x 12abc 1e5x 0b 0o9 1.5x 1_0 0xg 3.x .5e 08 0812 1.2.3} {
  catch {expr $e} m
  puts "$e -> [string map [list \n |] $m]"
}
