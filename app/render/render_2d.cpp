#include "app/render/render_2d.h"

#include "raster/drawer.h"

namespace app {
namespace {

struct Draw2DVisitor {
    Frame2D& frame;

    void operator()(const PointDraw& d) const {
        if (d.z) raster::draw_point(frame.color, frame.depth, d.p, *d.z, d.c);
        else raster::draw_point(frame.color, d.p, d.c);
    }
    void operator()(const LineDraw& d) const {
        if (d.z) raster::draw_line(frame.color, frame.depth, d.p0, d.p1, (*d.z)[0], (*d.z)[1], d.c0, d.c1);
        else if (d.c0 == d.c1) raster::draw_line(frame.color, d.p0, d.p1, d.c0);
        else raster::draw_line(frame.color, d.p0, d.p1, d.c0, d.c1);
    }
    void operator()(const WireframeDraw& d) const { raster::draw_triangle_wireframe(frame.color, d.p[0], d.p[1], d.p[2], d.c); }
    void operator()(const TriangleDraw& d) const {
        if (d.z)
            raster::draw_triangle(frame.color, frame.depth, d.p[0], d.p[1], d.p[2], (*d.z)[0], (*d.z)[1], (*d.z)[2], d.c[0], d.c[1], d.c[2]);
        else if (d.c[0] == d.c[1] && d.c[1] == d.c[2]) raster::draw_triangle(frame.color, d.p[0], d.p[1], d.p[2], d.c[0]);
        else raster::draw_triangle(frame.color, d.p[0], d.p[1], d.p[2], d.c[0], d.c[1], d.c[2]);
    }
};

}  // namespace

Frame2D render_2d(const Scene& scene) { return render_2d(scene, scene.width, scene.height); }

Frame2D render_2d(const Scene& scene, int width, int height) {
    Frame2D frame{raster::ColorImage(width, height, scene.background), raster::DepthImage(width, height, 1.0f)};
    for (const Draw2D& draw : scene.draws) std::visit(Draw2DVisitor{frame}, draw);
    return frame;
}

}  // namespace app
