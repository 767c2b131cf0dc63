# The Debian package (`tools/dev package`, docs/packaging.md): CPack's DEB generator over the
# install rules of the tree, from the `package` preset (the release build without
# -march=native, prefix /usr). The maintainer scripts are in packaging/deb/.

set(HOOP_DEB_MAINTAINER "hoopd maintainers <maintainers@users.noreply.hoopd.example>"
    CACHE STRING "The Maintainer field of the Debian package")
# The config directory the maintainer scripts look after: /etc/hoopd under the prefix /usr.
set(HOOP_CONFIG_DIR ${CMAKE_INSTALL_FULL_SYSCONFDIR}/hoopd)
set(deb_in ${PROJECT_SOURCE_DIR}/packaging/deb)
set(deb_out ${PROJECT_BINARY_DIR}/packaging/deb)

# /usr/share/doc/hoopd: the copyright file and a changelog, compressed as Debian wants
# (gzip -9, no name or time stamp). The changelog's date honours SOURCE_DATE_EPOCH.
string(TIMESTAMP HOOP_DEB_DATE "%a, %d %b %Y %H:%M:%S +0000" UTC)
configure_file(${deb_in}/changelog.in ${deb_out}/changelog @ONLY)
add_custom_command(OUTPUT ${deb_out}/changelog.gz
                   COMMAND gzip -9 -n -c ${deb_out}/changelog > ${deb_out}/changelog.gz
                   DEPENDS ${deb_out}/changelog VERBATIM)
add_custom_target(hoop_deb_changelog ALL DEPENDS ${deb_out}/changelog.gz)
install(FILES ${deb_in}/copyright ${deb_out}/changelog.gz DESTINATION ${CMAKE_INSTALL_DOCDIR})

# Maintainer scripts, and the conffile list: dpkg keeps an edited /etc/hoopd/hoopd.yaml on
# upgrade and removes it only on purge.
foreach(script postinst postrm)
  configure_file(${deb_in}/${script}.in ${deb_out}/${script} @ONLY)
endforeach()
configure_file(${deb_in}/prerm ${deb_out}/prerm COPYONLY)
file(WRITE ${deb_out}/conffiles "${HOOP_CONFIG_DIR}/hoopd.yaml\n")

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME hoopd)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT ${HOOP_DEB_MAINTAINER})
set(CPACK_PACKAGING_INSTALL_PREFIX ${CMAKE_INSTALL_PREFIX})
set(CPACK_STRIP_FILES ON)
set(CPACK_PACKAGE_DIRECTORY ${PROJECT_BINARY_DIR}/package)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_MAINTAINER ${HOOP_DEB_MAINTAINER})
set(CPACK_DEBIAN_PACKAGE_SECTION misc)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "real-time flight control of a Crazyflie through a thrown hoop")
# The extended description; CPack puts the summary before it, as its first line.
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION "hoopd is a real-time flight-control daemon that flies a Crazyflie 2.x
quadrotor through a hoop thrown through the air: motion capture (OptiTrack
NatNet or DDS) in, an SLQ-MPC planner, setpoints out over a Crazyradio, UDP
or SocketCAN. It runs as a systemd service (user hoopd, group hoop);
hoopctl talks to it, and hoopsim flies virtual-time trials of the scenarios
in /usr/share/hoopd/scenarios.")
# The libraries' packages, from dpkg-shlibdeps (dpkg-dev) on the installed executables.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# hoopsim's figures name DejaVu Sans (tools/hoopsim/plot/text.hpp); without it fontconfig
# substitutes another font, so the figures still draw: a recommendation, not a dependency.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "fonts-dejavu-core")
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA
    ${deb_out}/conffiles ${deb_out}/postinst ${deb_out}/prerm ${deb_out}/postrm)
# Scripts 0755, control files 0644, as dpkg and lintian expect, whatever the umask.
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION TRUE)

include(CPack)
