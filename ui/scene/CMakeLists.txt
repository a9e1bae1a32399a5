# The 3D view of the arm (OpenSceneGraph in a QOpenGLWidget).
smarm_layer(ui/scene SOURCES arm_overlay.cpp arm_view.cpp PUBLIC_LINK Qt5::Widgets ${OPENSCENEGRAPH_LIBRARIES} OpenGL::GL)
target_include_directories(smarm_scene SYSTEM PUBLIC ${OPENSCENEGRAPH_INCLUDE_DIRS})
