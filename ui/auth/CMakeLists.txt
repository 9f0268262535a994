# Sign-in and sign-off dialogs (docs/ROLES.md): they ask, core/auth decides.
target_sources(drillcal_ui PRIVATE login_dialog.cpp sign_in.cpp)
