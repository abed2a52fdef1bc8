proc p {} {
  set a 1
  catch {
    set b 2
    error x
  } m o
  return [dict get $o -errorline]
}
puts [p]
proc q {} {
  set a 1
  catch {
    set b 2
    foo
  } m o
  return [dict get $o -errorline]
}
puts [q]
proc r {} {
  catch {
    if 1 {
      error y
    }
  } m o
  return [dict get $o -errorline]
}
puts [r]
