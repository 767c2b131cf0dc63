# The service files, installed where systemd looks under the prefix (the default /usr/local
# matches the unit's ExecStart=/usr/local/bin/hoopd; systemd, sysusers, tmpfiles and udev all
# search /usr/local/lib as well as /usr/lib). The sysusers and tmpfiles snippets take the
# package's name, as those tools expect.
install(FILES hoopd.service DESTINATION lib/systemd/system)
install(FILES hoopd.sysusers DESTINATION lib/sysusers.d RENAME hoopd.conf)
install(FILES hoopd.tmpfiles DESTINATION lib/tmpfiles.d RENAME hoopd.conf)
install(FILES 99-crazyradio.rules DESTINATION lib/udev/rules.d)
