# SPDX-License-Identifier: GPL-2.0-only
# LAMMPS has no version macro: sets LAMMPS_VERSION_NUMBER = yyyymmdd from its version.h ("4 Jul 2026"),
# for the few API differences between the supported versions (README, "LAMMPS versions")
file(STRINGS ${LAMMPS_SOURCE_DIR}/src/version.h _lammps_version REGEX "define LAMMPS_VERSION ")
string(REGEX REPLACE ".*\"([0-9]+) ([A-Za-z]+) ([0-9]+)\".*" "\\3;\\2;\\1" _lammps_date "${_lammps_version}")
list(GET _lammps_date 0 _year)
list(GET _lammps_date 1 _month)
list(GET _lammps_date 2 _day)
set(_months Jan Feb Mar Apr May Jun Jul Aug Sep Oct Nov Dec)
list(FIND _months ${_month} _month_index)
math(EXPR LAMMPS_VERSION_NUMBER "${_year} * 10000 + (${_month_index} + 1) * 100 + ${_day}")
message(STATUS "LAMMPS version: ${LAMMPS_VERSION_NUMBER}")
