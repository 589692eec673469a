# Builds every object of this robot and installs it into MS/.
OPENRSDK_ROOT ?= /usr/local/OPEN_R_SDK
export OPENRSDK_ROOT
SUBDIRS = Hello

.PHONY: all install clean
all install clean:
	for dir in $(SUBDIRS); do $(MAKE) -C $$dir $@ || exit 1; done
