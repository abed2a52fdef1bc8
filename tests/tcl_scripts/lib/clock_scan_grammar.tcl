# Free-form clock scan: Tcl's date grammar (tclGetDate.y) token by token --
# dates, times, zones, relative items, their errors and columns (issue 18)
foreach s {"12/25/0" "12/25/00" "12/25/1" "2022 +1 month" "2022" "1999" "2022 1 month" "Jan 5 2022 +1 month" "+1 month" "2022-01-05 +1 month" "20221" "202" "12:00 2022" "1 2" "10" "0" "100" "Jan" "1/2" "12/25/2000 2022"} {
  if {[catch {clock scan $s -base 1700000000 -gmt 1} r]} { puts "$s -> ERR $r" } else { puts "$s -> $r" }
}
foreach s {"2020-01-05x10:00:00" "2020-01-05z10:00:00" "Jan 5 é" "  Jan  foo" "(c) Jan 5" "last monday" "last" "next jan" "stardate 12345.6" "5 ago" "today ago" "1 day ago 2 days" "99999999999999999999" "+0530" "10:00 est" "10:00 a.m." "EST dst 10:00" "monday +3 hours" "next 2 jan" "tomorrow" "2023-02-30" "13/45/2023"} {catch {clock scan $s -base 1700000000 -gmt 1} r; puts "$s -> $r"}
foreach base {1700000000 951782400 -86400000 1078012800} {
 foreach s {
  {thurs  7123456}
  {EDT2400  agotepoch}
  {cet}
  {7 99 nst  Tuesday}
  {a.m.P.M. 1234560 ((a)b)}
  {/ year a.m. 100}
  {+ 13foo}
  {thurs  ago13}
  {((a)b)  31bst}
  {0}
  {+ now 2023  fortnight february  0}
  {a  last}
  {this mon  ist  fortnight  }
  {100 thurs}
  {(x)}
  {Tuesday}
  {week foo/  last  last}
  {0 31 - february}
  {1}
  {20230105est  thurs }
  {tomorrow  Sept(x)  .  months}
  {min . éest Tuesday   }
  {dst }
  {cet cet t}
  {gmt  fortnight}
  {, P.M. + }
  {100 Jan ,}
  {1  secsSept  gmt  }
  {hourlast  thisfri, }
  {thurs  }
  {, thurs}
  {Jan stardate EDTx nst days}
  {0 /  }
  {sep.   - 1 pm}
  {Septdays  Jana ist123456}
  {-}
  {foo ist  foo  T é }
  {+ ago}
  {13 epochEDT}
  {tomorrow x }
  {123456  (x) }
  {fri,  foo}
  {fortnight 2400}
  {/  2023  hour foofebruary }
  {100}
  {bst epoch}
  {foo  daysista.m.  13 }
  {2400 100 31 Sept  12 ago}
  {   }
  {dsta.m. }
  {months nst  T bst 2023 101112}
  {P.M.  a  Jan  ((a)b)  T}
  {min mon  }
  {sep.}
  {x  fri,100  T a 99}
  {+dst hour}
  {EDT a.m.hour}
  {T a2400 }
  {thislast}
  {z   now ((a)b) jst 99}
  {monz20230105mon Jan  }
  {7a  dst/T}
  {, }
  {t z  ((a)b)}
  {jstgmtTuesday x mon.}
  {123456 (x) é :  :gmt }
  {2023 /T  bst}
  {13Tuesday }
  {foo february}
  {lastfri,(x)  this}
  {secs  weekhourdays }
  {gmt}
  {x 31  now}
  {istist7 thurs }
  {foo P.M. epochthis}
  {next}
  {jst  7}
  {min year dst  t}
  {lastam 13 T  cet  hour}
  {P.M. 2400 minweek yesterday }
  {2023  now}
  {today min}
  {tomorrow T 2400 a  this}
  {2023 101112  ,}
  {+ Jan thurs}
  {Jan  1001 zyear x}
  {123456}
  {P.M.  dst 1year  ist}
  {, a}
  {months2023 ((a)b)  100 z  yesterday}
  {min  tomorrow  gmtnstest  gmt}
  {z  cet}
  {Jan  a.m. (x)  }
  {Tuesday}
  {Tuesday}
  {a.m.}
  {week100 hour a.m.  101112 today }
  {am1istsecs  }
  {est}
  {stardate7  gmt}
  {P.M. tomorrow  20230105  a}
  {:}
  {x}
  {min bst 99 week year}
  {31z,  now stardate}
  {a.m.year t week}
  {100 last a  31.}
  {Jandstestago  }
  {pm mon  / Sept}
  {bst x gmt  a a}
  {P.M. 31  x T 123456  }
  {1  }
  {+ 99}
  {P.M. }
  {foo + 1}
  {secs 101112 min 99 xest}
  {yesterday monthsest((a)b)}
  {last}
  {fri,}
  {jst agomonths ago}
  {gmt  this 1  }
  {februarythis / sep.}
  {lastyesterday}
  {fri, 31now}
  {year 99}
  {nowfri, this , EDT}
  {fri,  fortnightthurs P.M.101112}
  {/ ago a  now +}
  {(x)}
  {/ ,  Jansep. stardate}
  {T99 100 foo}
  {today 20230105february sep.  jst}
  {cetsecs fri, ist  Tuesday T}
  {T week 101112}
  {ist today}
  {februarytomorrow  é}
  {last dst  yesterday tomorrow 100}
  {7 é months 1cet}
  {stardate  foo 7 (x) 997}
  {Jan cet  year}
  {, mona +31 }
  {this 12secs}
  {((a)b) am9920230105  a.m.}
  {12}
  {é  pm}
  {7  1  stardate  100  pm Jan}
  {Sept }
  {dstbst  é nst 100am }
  {gmt days now t  ,    }
  {z EDT  13 Tuesday}
  {fri, }
  {2023010599 9999tomorrow 31}
  {est101112}
  {2400 .sep.est week epoch}
  {jstyesterday T  }
  {20230105  20230105  ésecs  7}
  {jst}
  {gmt 7secs  123456  a.m.}
  {dst jst z  am100}
  {Jan fortnightthis  2400  20230105 est}
  {T today / 101112 days }
  {days :  x sep.}
  {t bst thurs a é fri,}
  {dstam}
  {Tuesday year}
  {Jan}
  {:12  stardate T}
  {x  1 }
  {ago z Sept  stardate}
  {123456  a  fri, epoch  /next }
  {12  (x)101112}
  {gmt 123456}
  {,yesterday next  est lastfortnight}
  {this12ago  fortnight}
  {this last  EDT}
  {P.M.}
  {cet fortnight  : sep.  fortnight bst}
  {a.m.  1 fortnight year}
  {100 thurs now100}
  {12}
  {nst}
  {Tuesday a.m.  secs est  am}
  {year ((a)b)   -Sept}
  {,  0}
  {(x) ((a)b)}
  {1 days  ((a)b) : epoch  13}
  {2023010599 123456  (x) 101112 ago}
  {tomorrow , jst  min  xnst}
  {this T T est}
  {P.M. year 2400}
  {thisthis Jan99 ,}
  {today 100 99  pma.m.}
  {12 }
  {months year}
  {2023  7  é}
  {this  31now ,}
  {, }
  {12  1SeptEDTsep.  2023}
  {+ 7}
  {Tuesdaynst  / 71212}
  {am  0 yesterday}
  {Tuesdaytomorrow}
  {.  + hour ist}
  {hourthurs epoch today  today +}
  {dst epoch 99 }
  {Tuesday ((a)b) 100  today z}
  {last  est 12  /fortnightz}
  {é . P.M.}
  {nst fortnight}
  {a((a)b) }
  {:thurs 20230105}
  {2023101112 (x) dst epoch}
  {sep. 101112 gmt today20230105}
  {/  31  Sept}
  {zT  a.m.  fri, t}
  {fortnight20230105dst}
  {weekgmt}
  {Jan  days x  Sept}
  {- Tuesday}
  {101112 cet}
  {mon  123456  2023}
  {days .tomorrow}
  {0 + - bst  next thurs}
  {hour dst  Jan}
  {february fooEDT  jst}
  {tomorrow  dst }
  {now}
  {0 Tuesday}
  {min -   a.m. stardate}
  {ist mon}
  {pm 100}
  {((a)b) pm mon months 12é  }
  {é}
  {((a)b)12  . bst a.m. 101112}
  {1 é  éSept a}
  {0 Jan  +}
  {cet}
  {x2023P.M.}
  {: -secspmbst}
  {T februarySept  mon z}
 } {
  if {[catch {clock scan $s -base $base -gmt 1} r]} {puts "$s => E $r"} else {puts "$s => $r"}
 }
}
