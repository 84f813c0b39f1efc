# Copies IN to OUT without its last 30 bytes: a recording killed in the middle
# of writing its last row (no line end).
file(READ ${IN} text)
string(LENGTH "${text}" length)
math(EXPR keep "${length} - 30")
string(SUBSTRING "${text}" 0 ${keep} cut)
file(WRITE ${OUT} "${cut}")
