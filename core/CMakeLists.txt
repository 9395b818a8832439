# The floor every module stands on: the error family, stop conditions and
# cancel tokens, seeded random streams, numbers in text. Nothing but the
# standard library.
itplan_module(core SOURCES src/Rng.cpp src/Numbers.cpp)
