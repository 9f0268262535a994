drillcal_core_module(
  NAME geometry
  SOURCES rotation.cpp pose.cpp similarity2d.cpp gaussian_radius.cpp
  DEPENDS common
  PRIVATE_LINK Boost::headers)
