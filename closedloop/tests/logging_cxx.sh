#!/bin/sh
# c++, logging each call to $BONDC_CXX_LOG: the cache tests count
# compilations with it. A checked-in file, so that its identity (part of
# the cache key) is the same for every test process and build tree.
echo call >> "${BONDC_CXX_LOG:-/dev/null}"
exec c++ "$@"
