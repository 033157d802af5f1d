# The Slovak and Czech translations: translations/*.ts, compiled into bebal_studio's resources (:/i18n/).
bebal_add_test(tst_translations SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/tst_translations.cpp LIBS bebal_studio)
# tools/check-translations.sh runs the same lupdate the build uses.
target_compile_definitions(tst_translations PRIVATE BEBAL_LUPDATE="$<TARGET_FILE:Qt6::lupdate>")
