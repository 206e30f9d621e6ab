#debug "tab\there \"quoted\" back\\slash \a\b\f\v\r\n \' é ünïcödé"
#debug "unknown \q escape"
#include concat("col", "ors.inc")
