# The system memory-stick trees of Sony's SDK root, OPEN_R/MS_ERS200/{BASIC,WLAN,WCONSOLE}/
# {memprot,nomemprot}/OPEN-R, which teams copy onto their stick before their own MW/ (Tekkotsu's
# make does). Sony's hold the robot's MIPS system objects; on the emulator aibo-robot provides
# the system objects itself, so these trees hold the same file names with our own stand-ins:
# a line saying what stands in for each, empty MW/CONF files a team overwrites, and WLAN's
# WLANDFLT.TXT with the network defaults the IPStack uses when a stick has no WLANCONF.TXT.
# Included from openr_emu/sdk/CMakeLists.txt; writes at configure time.

set(_system_basic
  OPEN-R/APERINIT.GZ OPEN-R/APERIOS.GZ OPEN-R/BOOTPARA OPEN-R/VERSION.txt OPEN-R/SYSTEM/VERSION
  OPEN-R/SYSTEM/CONF/EMON.CFG OPEN-R/SYSTEM/CONF/EXTOBJ.CFG OPEN-R/SYSTEM/CONF/OBJECT.CFG
  OPEN-R/SYSTEM/DATA/E/MSWATCH.DAT
  OPEN-R/SYSTEM/OBJS/DR.BIN OPEN-R/SYSTEM/OBJS/EMGCYMON.BIN OPEN-R/SYSTEM/OBJS/POWERMGR.BIN
  OPEN-R/SYSTEM/OBJS/SRVCMGR.BIN OPEN-R/SYSTEM/OBJS/SYSLOG.BIN OPEN-R/SYSTEM/OBJS/VR.BIN
  OPEN-R/SYSTEM/OBJS/VRAUCOMM.BIN OPEN-R/SYSTEM/OBJS/VRCOMM.BIN)
set(_system_wlan ${_system_basic}
  OPEN-R/SYSTEM/CONF/CARDDRV.CFG OPEN-R/SYSTEM/OBJS/IPSTACK.BIN OPEN-R/SYSTEM/OBJS/NETCONFS.BIN
  OPEN-R/SYSTEM/OBJS/TCPGW.BIN OPEN-R/SYSTEM/OBJS/WLANDRV.BIN OPEN-R/SYSTEM/OBJS/WLANENBL.BIN)
set(_system_wconsole ${_system_wlan}
  OPEN-R/SYSTEM/OBJS/ANTTCPIO.BIN OPEN-R/SYSTEM/OBJS/HOOK.BIN OPEN-R/SYSTEM/OBJS/HOOKACT.BIN)

set(_stand_in "# A stand-in of the AIBO ERS-210 emulator: aibo-robot provides Sony's system objects\n# and ignores this file; the robot's objects are those of MW/CONF/OBJECT.CFG.\n")
set(_wlan_defaults "# The robot's network when the stick has no WLANCONF.TXT (the emulator's IPStack reads\n# it; see docs/network.md). KEY=VALUE, as WLANCONF.TXT.\nHOSTNAME=AIBO\nETHER_IP=10.0.1.100\nETHER_NETMASK=255.255.255.0\nIP_GATEWAY=10.0.1.1\nESSID=AIBONET\nAPMODE=2\nCHANNEL=3\nWEPENABLE=1\nWEPKEY=AIBO2\n")

function(_openr_system_tree root files)
  foreach(file IN LISTS files)
    file(WRITE "${root}/${file}" "${_stand_in}")
  endforeach()
  foreach(cfg OBJECT CONNECT DESIGN DESIGNDB)
    file(WRITE "${root}/OPEN-R/MW/CONF/${cfg}.CFG"
         "# The team's own ${cfg}.CFG goes here (copied over this one).\n")
  endforeach()
endfunction()

foreach(protection memprot nomemprot)
  _openr_system_tree("${AIBO_SDK_ROOT}/OPEN_R/MS_ERS200/BASIC/${protection}" "${_system_basic}")
  _openr_system_tree("${AIBO_SDK_ROOT}/OPEN_R/MS_ERS200/WLAN/${protection}" "${_system_wlan}")
  _openr_system_tree("${AIBO_SDK_ROOT}/OPEN_R/MS_ERS200/WCONSOLE/${protection}"
                     "${_system_wconsole}")
  foreach(variant WLAN WCONSOLE)
    file(WRITE
         "${AIBO_SDK_ROOT}/OPEN_R/MS_ERS200/${variant}/${protection}/OPEN-R/SYSTEM/CONF/WLANDFLT.TXT"
         "${_wlan_defaults}")
  endforeach()
endforeach()
install(DIRECTORY "${AIBO_SDK_ROOT}/OPEN_R/MS_ERS200" DESTINATION OPEN_R)
