puts before
break
