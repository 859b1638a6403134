# embed.cmake: IN (a text file) -> OUT (a C file defining `const char NAME[]`, NUL-terminated).
file(READ "${IN}" hex HEX)
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "0x\\1," bytes "${hex}")
file(WRITE "${OUT}" "/* generated from ${IN} by scripts/embed.cmake: do not edit */\nconst char ${NAME}[] = {${bytes}0x00};\n")
