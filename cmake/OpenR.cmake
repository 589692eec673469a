# OpenR.cmake placeholder
