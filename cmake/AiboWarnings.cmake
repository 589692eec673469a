# aibo_target_warnings(target): the strict warning set for our own code.
# Robot code compiled through the SDK root never gets these.
function(aibo_target_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wshadow -Wno-unused-parameter
                                           $<$<COMPILE_LANGUAGE:CXX>:-Wnon-virtual-dtor>)
  if(AIBO_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
