# Warnings every Versor target is built with.
function(versor_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                           -Wno-sign-conversion -Werror=return-type
                                           # Vulkan structs are initialized as {sType}, the rest zero.
                                           -Wno-missing-field-initializers)
endfunction()
