# Warnings on and clean for all of ScourSPH's own targets: call scour_warnings(<target>).
function(scour_warnings target)
    target_compile_options(${target} PRIVATE
        $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wconversion
            -Wno-sign-conversion -Wnull-dereference -Wdouble-promotion>
        $<$<COMPILE_LANGUAGE:CUDA>:-Xcompiler=-Wall,-Wextra --expt-relaxed-constexpr -lineinfo>)
endfunction()

# Installs an executable into platforms/bin, the directory etc/bashrc puts on PATH.
function(scour_install_binary target)
    install(TARGETS ${target} RUNTIME DESTINATION ${SCOUR_INSTALL_BIN})
endfunction()
