# The service files. The unit and the tmpfiles snippet are templates that name the install
# prefix's directories (ExecStart= runs ${CMAKE_INSTALL_FULL_BINDIR}/hoopd, the config is in
# ${CMAKE_INSTALL_FULL_SYSCONFDIR}/hoopd); all four files are put in this build directory as
# they are installed, and the tests (tests/daemon/service) check those copies.
configure_file(hoopd.service.in hoopd.service @ONLY)
configure_file(hoopd.tmpfiles.in hoopd.tmpfiles @ONLY)
configure_file(hoopd.sysusers hoopd.sysusers COPYONLY)
configure_file(99-crazyradio.rules 99-crazyradio.rules COPYONLY)

# Where systemd, systemd-sysusers, systemd-tmpfiles and udev look under the prefix: lib/...,
# not CMAKE_INSTALL_LIBDIR (that is lib/x86_64-linux-gnu under /usr on Debian). They all read
# /usr/local/lib as well as /usr/lib, and Debian 12 reads /usr/lib/... and /lib/... alike.
# The sysusers and tmpfiles snippets take the package's name, as those tools expect.
set(dir ${CMAKE_CURRENT_BINARY_DIR})
install(FILES ${dir}/hoopd.service DESTINATION lib/systemd/system)
install(FILES ${dir}/hoopd.sysusers DESTINATION lib/sysusers.d RENAME hoopd.conf)
install(FILES ${dir}/hoopd.tmpfiles DESTINATION lib/tmpfiles.d RENAME hoopd.conf)
install(FILES ${dir}/99-crazyradio.rules DESTINATION lib/udev/rules.d)
