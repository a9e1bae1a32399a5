# The live plots and the figures drawn from them (Qt Widgets, Qwt, Svg); no OpenSceneGraph,
# no OpenGL, so that the figure plug-in below stays light.
smarm_layer(ui/plots
  SOURCES axis_fit.cpp band_caption.cpp change_line.cpp direction_arrows.cpp figure.cpp
          fixed_scale_draw.cpp grazing_marks.cpp heat_map_figure.cpp history_series.cpp
          hysteresis_figure.cpp plot_magnifier.cpp plot_panel.cpp plot_specs.cpp plot_style.cpp
          plot_zoomer.cpp pop_out_window.cpp run_overlay.cpp segment_curve.cpp tick_fit.cpp
          time_zones.cpp transformation_marks.cpp xy_plot.cpp
  PUBLIC_LINK Qt5::Widgets Qt5::Gui Qt5::Svg Qwt::Qwt)

# smarm_figures is the plug-in `smarm` loads for --png/--svg/--pdf (core/io/figure_plugin.hpp);
# it sits beside the executables so that they find it in the build tree as when installed.
add_library(smarm_figures MODULE figure_plugin.cpp)
target_link_libraries(smarm_figures PRIVATE smarm_plots smarm_warnings)
set_target_properties(smarm_figures PROPERTIES
  PREFIX "lib" OUTPUT_NAME smarm_figures
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/app
  CXX_VISIBILITY_PRESET hidden)
install(TARGETS smarm_figures LIBRARY DESTINATION ${SMARM_PLUGIN_INSTALL_DIR})
