# A Makefile in the style of Sony's samples: only OPENRSDK_ROOT changes
# between the real SDK and the emulator's (make OPENRSDK_ROOT=.../build/sdk).
OPENRSDK_ROOT ?= /usr/local/OPEN_R_SDK
INSTALLDIR = ../MS
CXX = $(OPENRSDK_ROOT)/bin/mipsel-linux-g++
STRIP = $(OPENRSDK_ROOT)/bin/mipsel-linux-strip
MKBIN = $(OPENRSDK_ROOT)/OPEN_R/bin/mkbin
STUBGEN = $(OPENRSDK_ROOT)/OPEN_R/bin/stubgen2
MKBINFLAGS = -p $(OPENRSDK_ROOT)
LIBS = -lObjectComm -lOPENR
CXXFLAGS = -O2 -g -I. -I$(OPENRSDK_ROOT)/OPEN_R/include/R4000 -I$(OPENRSDK_ROOT)/OPEN_R/include

.PHONY: all install clean

all: hello.bin

%.o: %.cc
	$(CXX) $(CXXFLAGS) -o $@ -c $<

HelloStub.cc: stub.cfg
	$(STUBGEN) stub.cfg

Hello.o: HelloStub.cc

hello.bin: HelloStub.o Hello.o hello.ocf
	$(MKBIN) $(MKBINFLAGS) -o $@ $^ $(LIBS)
	$(STRIP) $@

install: hello.bin
	mkdir -p $(INSTALLDIR)/OPEN-R/MW/OBJS
	gzip -c hello.bin > $(INSTALLDIR)/OPEN-R/MW/OBJS/HELLO.BIN

clean:
	rm -f *.o *.bin HelloStub.h HelloStub.cc def.h entry.h
	rm -f $(INSTALLDIR)/OPEN-R/MW/OBJS/HELLO.BIN
