# devices/: protocol codecs byte by byte, clients against the loopback simulators with every
# fault, the Aravis fake camera, and the device commands of drillcal-cli.
drillcal_add_test(NAME devices/codecs
                  SOURCES krl_value_test.cpp kvp_codec_test.cpp keyence_codec_test.cpp bmp_codec_test.cpp
                          insight_codec_test.cpp endpoint_test.cpp
                  LINK drillcal_devices)
