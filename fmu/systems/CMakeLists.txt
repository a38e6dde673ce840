# The papers' scenarios as SSP 1.0 systems: build/systems/<name>.ssp (SystemStructure.ssd and
# resources/*.fmu in one zip) and build/systems/<name>.ssd beside build/systems/resources/.
# The .ssp files are installed in share/aerowrench/systems/.
set(aerowrench_systems pk_contact pk_contact_isotropic pk_contact_realistic tf_tracking
  tf_tracking_nonoptimised tf_tracking_nonideal tf_tracking_realistic tf_tracking_n8
  tf_failure_n8 tf_failure_n8_unaware tf_failure_n8_fault_tolerant tf_failure_n7)
set(out ${CMAKE_BINARY_DIR}/systems)
set(fmus ${CMAKE_BINARY_DIR}/fmu/DronePlant.fmu ${CMAKE_BINARY_DIR}/fmu/DroneController.fmu)
set(outputs)
foreach(name ${aerowrench_systems})
  set(ssd ${CMAKE_CURRENT_SOURCE_DIR}/${name}.ssd)
  set(stage ${out}/stage/${name})
  add_custom_command(OUTPUT ${out}/${name}.ssp ${out}/${name}.ssd
    COMMAND ${CMAKE_COMMAND} -E rm -rf ${stage}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${stage}/resources ${out}/resources
    COMMAND ${CMAKE_COMMAND} -E copy ${ssd} ${stage}/SystemStructure.ssd
    COMMAND ${CMAKE_COMMAND} -E copy ${fmus} ${stage}/resources/
    COMMAND ${CMAKE_COMMAND} -E copy ${fmus} ${out}/resources/
    COMMAND ${CMAKE_COMMAND} -E copy ${ssd} ${out}/${name}.ssd
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/fmu/glue/write_zip.py ${out}/${name}.ssp ${stage}
            --store resources/ SystemStructure.ssd resources/DronePlant.fmu resources/DroneController.fmu
    DEPENDS ${ssd} ${fmus} DronePlant_fmu DroneController_fmu ${PROJECT_SOURCE_DIR}/fmu/glue/write_zip.py
    COMMENT "Packaging the ${name} system")
  list(APPEND outputs ${out}/${name}.ssp)
endforeach()
add_custom_target(aerowrench_systems ALL DEPENDS ${outputs})
install(FILES ${outputs} DESTINATION ${CMAKE_INSTALL_DATADIR}/aerowrench/systems)
