# The service from the wheel, as docker-compose.yml runs it (web and worker share the image).
# The view's bundle is committed in app/static, so building needs no node. Both stages install
# from requirements.lock: the versions CI tested, the build backend included. The image reads
# STEP files (the cad extra).
FROM python:3.11-slim AS build
WORKDIR /src
COPY . .
RUN pip install --no-cache-dir -c requirements.lock pip setuptools \
 && pip wheel --no-cache-dir --no-deps --no-build-isolation -c requirements.lock -w /wheels .

FROM python:3.11-slim
RUN useradd --create-home probepath
COPY --from=build /wheels /wheels
COPY requirements.lock /wheels/
RUN pip install --no-cache-dir -c /wheels/requirements.lock "$(ls /wheels/probepath-*.whl)[service,cad]" \
 && rm -rf /wheels
USER probepath
WORKDIR /home/probepath
# the numba kernels compiled once, into this user's cache (site-packages is not theirs to
# write): otherwise each worker process of the service compiles them on its first job (30 s)
RUN python -m planner.kernels
ENV PROBEPATH_DATA_DIR=/home/probepath/data PROBEPATH_HOST=0.0.0.0
EXPOSE 8000
CMD ["probepath", "serve"]
