# Plans out to the tools users have: CSV trajectories and MCAP for ROS 2 and
# Foxglove (its own writer of the specification and CDR encoder: Debian has
# no MCAP library). Neither GDAL nor cairo: the geographic exports are maps/'s.
find_package(ZLIB REQUIRED)  # CRC-32
itplan_module(export COMPONENT export
  SOURCES src/Formats.cpp src/Csv.cpp src/McapWriter.cpp src/RosMessages.cpp src/Mcap.cpp
  PUBLIC itplan_io
  PRIVATE ZLIB::ZLIB)
