# Session review for the engineer (library, detail, re-solve, compare, trend).
target_sources(drillcal_ui PRIVATE review_data.cpp session_table_model.cpp library_panel.cpp
               result_html.cpp resolve_panel.cpp session_detail_view.cpp compare_view.cpp
               trend_view.cpp review_page.cpp head_check_view.cpp)
