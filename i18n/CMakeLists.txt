# drillcal_i18n: the interface language (docs/TRANSLATION.md). Qt Linguist: `lupdate` collects the
# texts into translations/<area>_<lang>.ts (`ninja update_translations`, run by hand after adding
# texts; the .ts files are kept in git), `lrelease` builds the .qm files at every build and they are
# compiled into the program. The core's messages (core/common/text.h) are translated through the
# catalogue read from translations/core_<lang>.ts (i18n/core_catalogue.h).
find_package(Qt6 6.4 REQUIRED COMPONENTS Core LinguistTools)

drillcal_add_library(
  NAME drillcal_i18n
  SOURCES language.cpp core_catalogue.cpp
  PUBLIC_LINK drillcal_core Qt6::Core)

set(ts_dir ${PROJECT_SOURCE_DIR}/translations)
set(drillcal_languages de)
set(qt_areas ui_main ui_wizard ui_review report)

set(ts_files)
foreach(lang ${drillcal_languages})
  foreach(area ${qt_areas})
    list(APPEND ts_files ${ts_dir}/${area}_${lang}.ts)
  endforeach()
endforeach()
qt_add_lrelease(drillcal_i18n TS_FILES ${ts_files}
                QM_FILES_OUTPUT_VARIABLE qm_files)
qt_add_resources(drillcal_i18n "drillcal_translations" PREFIX "/i18n"
                 BASE ${CMAKE_CURRENT_BINARY_DIR} FILES ${qm_files})
set(core_ts)
foreach(lang ${drillcal_languages})
  list(APPEND core_ts ${ts_dir}/core_${lang}.ts ${ts_dir}/report_content_${lang}.ts)
endforeach()
qt_add_resources(drillcal_i18n "drillcal_core_messages" PREFIX "/i18n" BASE ${ts_dir}
                 FILES ${core_ts})

# `ninja update_translations`: the texts of each area into its .ts (kept translations stay; texts
# gone from the code are dropped). Line numbers are left out so a moved line changes no .ts.
set(src ${PROJECT_SOURCE_DIR})
file(GLOB ui_main_sources ${src}/ui/*.cpp ${src}/ui/*.h ${src}/ui/auth/*.cpp ${src}/ui/auth/*.h
     ${src}/app/gui/*.cpp ${src}/app/gui/*.h)
file(GLOB ui_wizard_sources ${src}/ui/wizard/*.cpp ${src}/ui/wizard/*.h)
file(GLOB ui_review_sources ${src}/ui/review/*.cpp ${src}/ui/review/*.h)
# The report's layout (Qt, tr()) and its content (plain C++, DRILLCAL_TEXT, through the catalogue).
set(report_sources ${src}/report/session_report.cpp ${src}/report/report_graphics.cpp)
set(report_content_sources ${src}/report/report_content.cpp ${src}/report/report_content.h)
file(GLOB_RECURSE core_sources ${src}/core/*.cpp ${src}/core/*.h ${src}/devices/*.cpp
     ${src}/devices/*.h)
set(lupdate_options -locations none -no-obsolete -silent)
set(update_commands)
foreach(lang ${drillcal_languages})
  foreach(area ${qt_areas})
    list(APPEND update_commands COMMAND Qt6::lupdate ${lupdate_options} ${${area}_sources} -ts
         ${ts_dir}/${area}_${lang}.ts)
  endforeach()
  # The core's marked messages only (DRILLCAL_TEXT; the core has no tr()).
  list(APPEND update_commands COMMAND Qt6::lupdate ${lupdate_options} -tr-function-alias
       QT_TR_NOOP=DRILLCAL_TEXT ${core_sources} -ts ${ts_dir}/core_${lang}.ts)
  list(APPEND update_commands COMMAND Qt6::lupdate ${lupdate_options} -tr-function-alias
       QT_TR_NOOP=DRILLCAL_TEXT ${report_content_sources} -ts ${ts_dir}/report_content_${lang}.ts)
endforeach()
add_custom_target(update_translations ${update_commands}
                  COMMENT "lupdate: translations/*.ts from the sources" VERBATIM)
