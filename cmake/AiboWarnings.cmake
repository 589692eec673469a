# aibo_target_warnings(target): the strict warning set for our own code.
# Robot code compiled through the SDK root never gets these.
function(aibo_target_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wshadow -Wnon-virtual-dtor
                                           -Wno-unused-parameter)
  if(AIBO_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
