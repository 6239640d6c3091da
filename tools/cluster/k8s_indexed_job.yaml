# Label many drives on Kubernetes with an Indexed Job: pod i processes shard i of N.
#   kubectl apply -f tools/cluster/k8s_indexed_job.yaml
# `--shard auto` reads JOB_COMPLETION_INDEX (set by Kubernetes) and LANDMARKER_SHARD_COUNT (set
# below to the same number as `completions`). Drives already DONE in /data/out are skipped, so a
# retried pod only does what is missing. Merge afterwards with
#   landmarker merge-coco /data/out/*/coco/*.json --output /data/out/merged_coco.json
apiVersion: batch/v1
kind: Job
metadata:
  name: landmarker
spec:
  completionMode: Indexed
  completions: 4
  parallelism: 4
  backoffLimit: 8
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: landmarker
          image: registry.example.com/landmarker:0.1.0   # an image with landmarker installed
          command: ["landmarker", "batch",
                    "--manifest", "/data/drives.txt",
                    "--output", "/data/out",
                    "--shard", "auto",
                    "--jobs", "1",
                    "--progress", "json"]
          env:
            - name: LANDMARKER_SHARD_COUNT
              value: "4"          # must equal spec.completions
          resources:
            requests: {cpu: "2", memory: 4Gi}
            limits: {memory: 6Gi}
          volumeMounts:
            - {name: data, mountPath: /data}
      volumes:
        - name: data
          persistentVolumeClaim:
            claimName: landmarker-data
